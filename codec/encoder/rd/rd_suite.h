// The rate-distortion suite: runs codecs on a mesh, measures every decodable state against the
// input with the Metro-style metric, and summarises (frontiers, rates, gains).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/rd/rd_codec.h"

namespace semiwave::rd {

// One measured state: a row of the suite's CSV.
struct RdPoint {
  std::string mesh, codec, setting;
  int level = 0;
  uint64_t bytes = 0;
  double bpv = 0;                           // 8 * bytes / input vertex count
  double rms = 0, hausdorff = 0, psnr = 0;  // against the input (surface_distance.h)
  double decode_seconds = 0;
  size_t decoded_vertices = 0;
};

// Runs every codec on `input` and measures each state it reports. Stops at the first codec
// error (its Status, prefixed with the codec's name).
Result<std::vector<RdPoint>> run_rd(const std::string& mesh_name, const TriMesh& input,
                                    const std::vector<const RdCodec*>& codecs,
                                    const DistanceOptions& metric = {});

// Upper envelope of a set of points in the (bpv, psnr) plane: the points no other point beats
// at a lower or equal rate, by increasing rate (and so increasing PSNR).
std::vector<RdPoint> upper_envelope(std::vector<RdPoint> points);

// The best PSNR among `points` at a rate at or under `bpv`; -infinity when none is that cheap.
double best_psnr_at(const std::vector<RdPoint>& points, double bpv);

// Points of one codec family: codec name `family` or `family[...]` (so "simplify+draco" takes
// both simplifiers, and "draco" does not take "draco-lod").
std::vector<RdPoint> select_codec(const std::vector<RdPoint>& points, const std::string& family);

// CSV with header mesh,codec,setting,level,bytes,bpv,rms,hausdorff,psnr,decode_seconds
// (infinite PSNR written "inf"). Appends rows when `append` (no second header).
Status write_csv(const std::string& path, const std::vector<RdPoint>& points, bool append);

// A gnuplot script plotting PSNR against bits per vertex (log rate axis) for one mesh: one
// line per progressive setting (Semiwave steps, LOD chains), single-rate points, and the upper
// envelope of each single-rate family. Writes `<stem>.dat` and `<stem>.gp`; the script renders
// `<stem>.svg`. Returns the script's path.
Result<std::string> write_plot(const std::string& stem, const std::string& mesh_name,
                               const std::vector<RdPoint>& points);

// The rates the summary reports by default (bits per input vertex).
inline const std::vector<double>& default_summary_rates() {
  static const std::vector<double> rates = {0.5, 1, 2, 4, 8, 16};
  return rates;
}

// The point of `points` with the highest PSNR (for Semiwave: the finest level of the finest
// step); a default RdPoint with psnr = -infinity when `points` is empty.
RdPoint best_point(const std::vector<RdPoint>& points);

// The summary: at each rate, every codec family's best PSNR at or under it, Semiwave's,
// Semiwave's gain over the best alternative, and the Hausdorff distance (% of the bbox diagonal)
// of the Semiwave point that gives its PSNR. A last line gives the subject's best point (highest
// PSNR: its rate, PSNR and Hausdorff). `families` are codec families; the one named `subject` is
// compared against the others.
std::string summary_table(const std::string& mesh_name, const std::vector<RdPoint>& points,
                          const std::vector<std::string>& families, const std::string& subject,
                          const std::vector<double>& rates = default_summary_rates());

}  // namespace semiwave::rd
