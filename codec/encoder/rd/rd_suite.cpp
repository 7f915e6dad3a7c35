#include "codec/encoder/rd/rd_suite.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>

namespace semiwave::rd {
namespace {

std::string format_double(double x, const char* format = "%.6g") {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (std::isnan(x)) return "nan";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// Quotes for gnuplot string literals.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

Result<std::vector<RdPoint>> run_rd(const std::string& mesh_name, const TriMesh& input,
                                    const std::vector<const RdCodec*>& codecs,
                                    const DistanceOptions& metric) {
  if (input.positions.empty() || input.triangles.empty()) {
    return Status(StatusCode::kInvalidMesh, "rd: empty input mesh " + mesh_name);
  }
  const SurfaceDistanceReference reference(input, metric);
  const double vertices = static_cast<double>(input.positions.size());
  std::vector<RdPoint> points;
  for (const RdCodec* codec : codecs) {
    const std::string name = codec->name();
    const Status status = codec->run(input, [&](DecodedState&& state) {
      const SurfaceDistance d = reference.measure(state.mesh);
      RdPoint p;
      p.mesh = mesh_name;
      p.codec = name;
      p.setting = state.setting;
      p.level = state.level;
      p.bytes = state.bytes;
      p.bpv = 8.0 * static_cast<double>(state.bytes) / vertices;
      p.rms = d.rms;
      p.hausdorff = d.hausdorff;
      p.psnr = d.psnr;
      p.decode_seconds = state.decode_seconds;
      p.decoded_vertices = state.mesh.positions.size();
      points.push_back(std::move(p));
    });
    if (!status.is_ok()) {
      return Status(status.code(), name + " on " + mesh_name + ": " + status.message());
    }
  }
  return points;
}

std::vector<RdPoint> upper_envelope(std::vector<RdPoint> points) {
  std::sort(points.begin(), points.end(), [](const RdPoint& a, const RdPoint& b) {
    return a.bpv != b.bpv ? a.bpv < b.bpv : a.psnr > b.psnr;
  });
  std::vector<RdPoint> envelope;
  for (RdPoint& p : points) {
    if (envelope.empty() || p.psnr > envelope.back().psnr) envelope.push_back(std::move(p));
  }
  return envelope;
}

double best_psnr_at(const std::vector<RdPoint>& points, double bpv) {
  double best = -std::numeric_limits<double>::infinity();
  for (const RdPoint& p : points) {
    if (p.bpv <= bpv) best = std::max(best, p.psnr);
  }
  return best;
}

RdPoint best_point(const std::vector<RdPoint>& points) {
  RdPoint best;
  best.psnr = -std::numeric_limits<double>::infinity();
  for (const RdPoint& p : points) {
    if (p.psnr > best.psnr || (p.psnr == best.psnr && p.bpv < best.bpv)) best = p;
  }
  return best;
}

std::vector<RdPoint> select_codec(const std::vector<RdPoint>& points, const std::string& family) {
  std::vector<RdPoint> out;
  for (const RdPoint& p : points) {
    if (p.codec == family || starts_with(p.codec, family + "[")) out.push_back(p);
  }
  return out;
}

Status write_csv(const std::string& path, const std::vector<RdPoint>& points, bool append) {
  std::ofstream out(path, append ? std::ios::app : std::ios::trunc);
  if (!out) return Status(StatusCode::kIoError, "cannot write " + path);
  if (!append) out << "mesh,codec,setting,level,bytes,bpv,rms,hausdorff,psnr,decode_seconds\n";
  for (const RdPoint& p : points) {
    out << p.mesh << ',' << p.codec << ',' << p.setting << ',' << p.level << ',' << p.bytes << ','
        << format_double(p.bpv) << ',' << format_double(p.rms) << ',' << format_double(p.hausdorff)
        << ',' << format_double(p.psnr, "%.4f") << ',' << format_double(p.decode_seconds) << '\n';
  }
  if (!out) return Status(StatusCode::kIoError, "write failed: " + path);
  return Status::ok();
}

Result<std::string> write_plot(const std::string& stem, const std::string& mesh_name,
                               const std::vector<RdPoint>& points) {
  // Curves: progressive settings (level > 0 somewhere) are lines through their levels;
  // single-rate families are points plus their envelope.
  std::map<std::string, std::map<std::string, std::vector<RdPoint>>> by_codec;
  std::map<std::string, bool> progressive;
  for (const RdPoint& p : points) {
    if (!std::isfinite(p.psnr) || p.bpv <= 0) continue;  // a log axis cannot show them
    by_codec[p.codec][p.setting].push_back(p);
    if (p.level > 0) progressive[p.codec] = true;
  }
  const std::string data_path = stem + ".dat";
  std::ofstream data(data_path);
  if (!data) return Status(StatusCode::kIoError, "cannot write " + data_path);
  struct Curve {
    std::string title, style;
  };
  std::vector<Curve> curves;
  auto block = [&](const std::vector<RdPoint>& ps, const std::string& title,
                   const std::string& style) {
    data << "# " << title << '\n';
    for (const RdPoint& p : ps)
      data << format_double(p.bpv) << ' ' << format_double(p.psnr) << '\n';
    data << "\n\n";
    curves.push_back({title, style});
  };
  // Semiwave's streams in distinct colours; each baseline family in one colour, its
  // progressive chains dashed and titled once so the key stays readable.
  const char* semiwave_colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                    "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
  const char* family_colours[] = {"#7f7f7f", "#bcbd22", "#8c564b", "#e377c2", "#17becf"};
  size_t semiwave_index = 0, family_index = 0;
  for (auto& [codec, settings] : by_codec) {
    const bool is_subject = starts_with(codec, "semiwave");
    const std::string family_colour =
        std::string("'") + family_colours[family_index % std::size(family_colours)] + "'";
    if (!is_subject) ++family_index;
    if (progressive[codec]) {
      bool titled = false;
      for (auto& [setting, ps] : settings) {
        std::sort(ps.begin(), ps.end(),
                  [](const RdPoint& a, const RdPoint& b) { return a.level < b.level; });
        if (is_subject) {
          // "<setting> predicted" sorts right after "<setting>": same colour, dashed.
          const bool prediction =
              setting.size() > 10 && setting.compare(setting.size() - 10, 10, " predicted") == 0;
          if (prediction && semiwave_index > 0) --semiwave_index;
          const std::string colour =
              std::string("'") + semiwave_colours[semiwave_index++ % std::size(semiwave_colours)] +
              "'";
          block(ps, codec + " " + setting,
                std::string(prediction ? "with linespoints lw 1.5 dt 2 pt 6 ps 0.6 lc rgb "
                                       : "with linespoints lw 2.5 pt 7 ps 0.7 lc rgb ") +
                    colour);
        } else {
          block(ps, codec + " (" + std::to_string(settings.size()) + " chains)",
                std::string("with linespoints lw 1 pt 6 ps 0.4 dt 2 lc rgb ") + family_colour +
                    (titled ? " notitle" : ""));
          titled = true;
        }
      }
    } else {
      std::vector<RdPoint> all;
      for (auto& [setting, ps] : settings) all.insert(all.end(), ps.begin(), ps.end());
      block(all, codec + " points", "with points pt 1 ps 0.5 lc rgb " + family_colour + " notitle");
      block(upper_envelope(all), codec + " envelope", "with lines lw 2 lc rgb " + family_colour);
    }
  }
  data.close();
  const std::string script_path = stem + ".gp";
  std::ofstream gp(script_path);
  if (!gp) return Status(StatusCode::kIoError, "cannot write " + script_path);
  std::string data_name = data_path.substr(data_path.find_last_of('/') + 1);
  std::string svg_name = stem.substr(stem.find_last_of('/') + 1) + ".svg";
  gp << "# Rate-distortion plot of " << mesh_name << " (written by semiwave rd)\n"
     << "# Run from this directory: gnuplot "
     << script_path.substr(script_path.find_last_of('/') + 1)
     << "\nset terminal svg size 1100,640 dynamic font 'Helvetica,13' background '#ffffff'\n"
     << "set output " << quoted(svg_name) << "\n"
     << "set title " << quoted(mesh_name + ": PSNR against rate (Metro RMS, bbox diagonal)") << "\n"
     << "set logscale x 2\nset xlabel 'bits per input vertex'\nset ylabel 'PSNR (dB)'\n"
     << "set grid\nset key outside right top font ',10'\nset xrange [*:*]\n"
     << "plot";
  for (size_t i = 0; i < curves.size(); ++i) {
    gp << (i ? ", \\\n    " : " ") << quoted(data_name) << " index " << i << " using 1:2 "
       << (curves[i].style.find("notitle") != std::string::npos
               ? ""
               : "title " + quoted(curves[i].title) + " ")
       << curves[i].style;
  }
  gp << "\n";
  if (!gp) return Status(StatusCode::kIoError, "write failed: " + script_path);
  return script_path;
}

std::string summary_table(const std::string& mesh_name, const std::vector<RdPoint>& points,
                          const std::vector<std::string>& families, const std::string& subject,
                          const std::vector<double>& rates) {
  std::ostringstream out;
  const std::vector<RdPoint> mine = select_codec(points, subject);
  std::vector<std::string> others;
  for (const std::string& f : families) {
    if (f != subject) others.push_back(f);
  }
  char line[256];
  out << mesh_name << ": best PSNR (dB) at or under each rate\n";
  std::snprintf(line, sizeof line, "%8s", "bpv");
  out << line;
  for (const std::string& f : others) {
    std::snprintf(line, sizeof line, " %24s", f.c_str());
    out << line;
  }
  std::snprintf(line, sizeof line, " %10s %8s %9s\n", subject.c_str(), "gain", "haus%diag");
  out << line;
  for (double r : rates) {
    std::snprintf(line, sizeof line, "%8.2f", r);
    out << line;
    double best_other = -std::numeric_limits<double>::infinity();
    for (const std::string& f : others) {
      const double v = best_psnr_at(select_codec(points, f), r);
      best_other = std::max(best_other, v);
      std::snprintf(
          line, sizeof line, " %24s",
          v == -std::numeric_limits<double>::infinity() ? "-" : format_double(v, "%.2f").c_str());
      out << line;
    }
    std::vector<RdPoint> affordable;
    for (const RdPoint& p : mine) {
      if (p.bpv <= r) affordable.push_back(p);
    }
    const RdPoint at = best_point(affordable);
    const double s = at.psnr;
    const bool have = std::isfinite(s) && std::isfinite(best_other);
    std::snprintf(
        line, sizeof line, " %10s %8s %9s\n",
        s == -std::numeric_limits<double>::infinity() ? "-" : format_double(s, "%.2f").c_str(),
        have ? format_double(s - best_other, "%+.2f").c_str() : "-",
        affordable.empty() ? "-" : format_double(100 * at.hausdorff, "%.3f").c_str());
    out << line;
  }
  const RdPoint finest = best_point(mine);
  if (!mine.empty()) {
    out << subject << " best point: " << finest.setting << " level " << finest.level << ", "
        << format_double(finest.bpv, "%.2f") << " bpv, " << format_double(finest.psnr, "%.2f")
        << " dB, Hausdorff " << format_double(100 * finest.hausdorff, "%.3f")
        << " % of the diagonal\n";
  }
  return out.str();
}

}  // namespace semiwave::rd
