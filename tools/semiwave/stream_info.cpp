#include "tools/semiwave/stream_info.h"

#include <zstd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <vector>

#include "codec/common/wavelet.h"
#include "codec/decoder/semiwave_decoder.hpp"
#include "format/chunks.h"
#include "format/coefficient_layout.h"
#include "format/container.h"
#include "format/layered_chunks.h"
#include "format/region_index.h"
#include "tools/semiwave/command.h"

namespace semiwave::cli {
namespace {

const char* transform_name(uint8_t t) {
  return t <= format::kTransformButterflyNormalCrease
             ? wavelet_transform_name(static_cast<WaveletTransform>(t))
             : "unknown";
}

const char* coding_name(uint8_t coding) {
  switch (coding) {
    case format::kCodingZigzagVarintPlanarZstd:
      return "planar";
    case format::kCodingPerPartLayout:
      return "per-part layout";
    default:
      return "unknown";
  }
}

// The layout byte of a coding-1 part: the first byte of its zstd content, decompressed
// alone (the frame may be corrupt: -1 then).
int first_content_byte(const uint8_t* frame, size_t size) {
  ZSTD_DStream* z = ZSTD_createDStream();
  if (z == nullptr) return -1;
  uint8_t byte = 0;
  ZSTD_inBuffer in = {frame, size, 0};
  ZSTD_outBuffer out = {&byte, 1, 0};
  while (out.pos == 0 && in.pos < in.size) {
    const size_t before = in.pos;
    const size_t r = ZSTD_decompressStream(z, &out, &in);
    if (ZSTD_isError(r) || (out.pos == 0 && (r == 0 || in.pos == before))) break;
  }
  ZSTD_freeDStream(z);
  return out.pos == 1 ? byte : -1;
}

// F0 from the description's header (0 if none).
nlohmann::json h_faces(const nlohmann::json& j) {
  return j.contains("header") ? j["header"]["base_faces"] : nlohmann::json(0);
}

// Format 2.0's HEAD (into j["header"]) and LAYR units (into the chunk's entry).
void describe_layered_chunk(const format::ChunkView& c, nlohmann::json* j, nlohmann::json* cj) {
  std::string why;
  static format::LayeredHeader header;
  if (c.type == format::kChunkHeader &&
      format::parse_layered_header(c.payload, c.length, &header, &why) ==
          format::FormatStatus::kOk) {
    (*j)["header"] = {
        {"transform", transform_name(header.transform)},
        {"update", wavelet_update_name(static_cast<WaveletUpdate>(header.update))},
        {"levels", header.levels},
        {"base_vertices", header.base_vertex_count},
        {"base_faces", header.base_face_count},
        {"finest_faces", format::level_face_count(header.base_face_count, header.levels)},
        {"bbox_min", header.bbox_min},
        {"bbox_max", header.bbox_max},
        {"steps", {{{"normal", header.step_normal}, {"tangent", header.step_tangent}}}},
        {"step_base", header.step_base}};
  }
  std::vector<format::LayerUnit> units;
  size_t header_size = 0;
  if (c.type == format::kChunkLayer &&
      format::parse_layer_chunk_header(c.payload, c.length, header.levels, header.base_face_count,
                                       &units, &header_size, &why,
                                       header.step_base > 0) == format::FormatStatus::kOk) {
    nlohmann::json list = nlohmann::json::array();
    for (const format::LayerUnit& u : units) {
      list.push_back({{"level", u.level},
                      {"plane", u.plane},
                      {"first_face", u.first_face},
                      {"faces", u.face_count},
                      {"continues", u.continues}});
    }
    (*cj)["units"] = list;
  }
  format::RegionIndex index;
  if (c.type == format::kChunkRegionIndex &&
      format::parse_region_index(c.payload, c.length, header.base_face_count, header.levels, &index,
                                 &why) == format::FormatStatus::kOk) {
    nlohmann::json groups = nlohmann::json::array();
    for (const format::RegionGroup& g : index.groups) {
      groups.push_back({{"first_face", g.first_face},
                        {"faces", g.face_count},
                        {"bbox_min", g.bbox_min},
                        {"bbox_max", g.bbox_max}});
    }
    nlohmann::json sizes = nlohmann::json::array(), served = nlohmann::json::array(),
                   levels = nlohmann::json::array();
    for (const format::IndexedChunk& ic : index.chunks) {
      sizes.push_back(ic.size);
      served.push_back(ic.group);
      levels.push_back(ic.levels);
    }
    (*cj)["region_index"] = {{"groups", groups},
                             {"chunk_bytes", sizes},
                             {"chunk_groups", served},
                             {"chunk_levels", levels}};
  }
}

}  // namespace

int print_stream_info(const std::string& path, bool json) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return report_error(Status(StatusCode::kIoError, "cannot open '" + path + "'"));
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  nlohmann::json j;
  j["file"] = path;
  j["bytes"] = bytes.size();
  format::Preamble pre;
  const format::FormatStatus ps = format::parse_preamble(bytes.data(), bytes.size(), &pre);
  if (ps == format::FormatStatus::kOk || ps == format::FormatStatus::kUnsupportedVersion) {
    j["format_version"] = std::to_string(pre.major) + "." + std::to_string(pre.minor);
  }
  // Chunks by framing alone, so a description survives a chunk the decoder rejects.
  nlohmann::json chunks = nlohmann::json::array();
  size_t pos = format::kPreambleSize;
  int coding = -1;  // from HEAD, once read
  while (ps == format::FormatStatus::kOk && pos < bytes.size()) {
    format::ChunkView c;
    const format::FormatStatus s =
        format::parse_chunk(bytes.data() + pos, bytes.size() - pos, 0xFFFFFFFFu, &c);
    nlohmann::json cj = {{"index", chunks.size()}, {"offset", pos}};
    if (s == format::FormatStatus::kNeedMoreData) {
      cj["type"] =
          bytes.size() - pos >= 4 ? format::chunk_type_name(format::load_u32(&bytes[pos])) : "?";
      cj["truncated"] = true;
      chunks.push_back(cj);
      break;
    }
    cj["type"] = format::chunk_type_name(c.type);
    cj["payload_bytes"] = c.length;
    cj["chunk_bytes"] = c.total_size;
    cj["crc_ok"] = s == format::FormatStatus::kOk;
    std::string why;
    if (pre.major == format::kLayeredMajorVersion && s == format::FormatStatus::kOk) {
      describe_layered_chunk(c, &j, &cj);
    } else if (c.type == format::kChunkHeader && s == format::FormatStatus::kOk) {
      format::StreamHeader h;
      if (format::parse_header(c.payload, c.length, &h, &why) == format::FormatStatus::kOk) {
        nlohmann::json hj;
        hj["flags"] = h.flags;
        hj["transform"] = transform_name(h.transform);
        hj["update"] = wavelet_update_name(static_cast<WaveletUpdate>(h.update));
        hj["levels"] = h.levels;
        hj["coefficient_coding"] = h.coefficient_coding;
        hj["coefficient_coding_name"] = coding_name(h.coefficient_coding);
        coding = h.coefficient_coding;
        hj["base_vertices"] = h.base_vertex_count;
        hj["base_faces"] = h.base_face_count;
        hj["finest_faces"] = format::level_face_count(h.base_face_count, h.levels);
        hj["bbox_min"] = h.bbox_min;
        hj["bbox_max"] = h.bbox_max;
        nlohmann::json steps = nlohmann::json::array();
        for (const auto& st : h.steps) steps.push_back({{"normal", st[0]}, {"tangent", st[1]}});
        hj["steps"] = steps;
        j["header"] = hj;
      }
    } else if (c.type == format::kChunkLevel && s == format::FormatStatus::kOk) {
      format::LevelChunkHeader h;
      if (format::parse_level_chunk_header(c.payload, c.length, &h, &why) ==
          format::FormatStatus::kOk) {
        cj["level"] = h.level;
        cj["part"] = h.part;
        cj["parts"] = h.part_count;
        cj["first_vertex"] = h.first_vertex;
        cj["vertices"] = h.vertex_count;
        if (coding == format::kCodingZigzagVarintPlanarZstd) cj["layout"] = "planar";
        if (coding == format::kCodingPerPartLayout) {
          const int layout = first_content_byte(c.payload + format::kLevelChunkHeaderSize,
                                                c.length - format::kLevelChunkHeaderSize);
          cj["layout"] =
              layout < 0 ? "unreadable" : format::part_layout_name(static_cast<uint8_t>(layout));
        }
      }
    }
    chunks.push_back(cj);
    pos += c.total_size;
  }
  j["chunks"] = chunks;

  // The decoder's view: which levels come out and how many bytes each needs.
  Decoder d;
  nlohmann::json levels = nlohmann::json::array();
  int ready = 0;
  std::vector<size_t> ends = {std::min(bytes.size(), format::kPreambleSize)};
  for (const auto& c : chunks) {
    if (c.contains("chunk_bytes"))
      ends.push_back(c["offset"].get<size_t>() + c["chunk_bytes"].get<size_t>());
  }
  ends.push_back(bytes.size());
  size_t fed = 0;
  for (size_t end : ends) {
    if (end < fed) continue;
    if (d.feed(bytes.data() + fed, end - fed) != SWV_OK) break;
    const size_t i = end - 1;
    fed = end;
    if (d.levels_ready() > ready) {
      ready = d.levels_ready();
      std::vector<float> xyz;
      std::vector<uint32_t> idx;
      if (d.mesh(ready - 1, &xyz, &idx) == SWV_OK) {
        levels.push_back({{"level", ready - 1},
                          {"vertices", xyz.size() / 3},
                          {"triangles", idx.size() / 3},
                          {"bytes_needed", i + 1}});
      }
    }
  }
  const swv_status status = d.error() != SWV_OK ? d.error() : d.finish();
  j["levels"] = levels;
  j["valid"] = status == SWV_OK;
  if (status != SWV_OK) j["error"] = d.error_message();

  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    if (j.contains("format_version")) {
      std::cout << path << ": Semiwave stream " << j["format_version"].get<std::string>() << ", "
                << bytes.size() << " bytes\n";
    } else {
      std::cout << path << ": " << bytes.size() << " bytes, no readable stream header\n";
    }
    if (j.contains("header")) {
      const auto& h = j["header"];
      std::cout << "  transform " << h["transform"].get<std::string>() << ", update "
                << h["update"].get<std::string>() << ", levels " << h["levels"] << ", base "
                << h["base_vertices"] << " vertices / " << h["base_faces"] << " faces, finest "
                << h["finest_faces"] << " faces\n";
      if (h.contains("coefficient_coding")) {
        std::cout << "  coefficient coding " << h["coefficient_coding"] << " ("
                  << h["coefficient_coding_name"].get<std::string>() << ")\n";
      } else {
        std::cout << "  bit-plane layers (format 2), one step for every level\n";
        if (h.value("step_base", 0.0) > 0) {
          std::printf("  base units refine the base in steps of %.6g\n",
                      h["step_base"].get<double>());
        }
      }
      std::cout << "  bbox min " << h["bbox_min"].dump() << " max " << h["bbox_max"].dump() << "\n";
      for (size_t k = 0; k < h["steps"].size(); ++k) {
        std::printf("  level %zu steps: normal %.6g, tangent %.6g\n", k + 1,
                    h["steps"][k]["normal"].get<double>(), h["steps"][k]["tangent"].get<double>());
      }
      std::fflush(stdout);
    }
    std::cout << "  chunks:\n";
    for (const auto& c : chunks) {
      std::cout << "    #" << c["index"] << " " << c["type"].get<std::string>() << " at byte "
                << c["offset"];
      if (c.contains("truncated")) {
        std::cout << ": truncated\n";
        continue;
      }
      std::cout << ", " << c["chunk_bytes"] << " bytes";
      if (c.contains("level")) {
        std::cout << " (level " << c["level"] << ", part " << c["part"] << "/" << c["parts"] << ", "
                  << c["vertices"] << " vertices";
        if (c.contains("layout")) std::cout << ", " << c["layout"].get<std::string>();
        std::cout << ")";
      }
      if (c.contains("units")) {
        std::cout << " (";
        for (size_t u = 0; u < c["units"].size(); ++u) {
          const auto& unit = c["units"][u];
          std::cout << (u ? ", " : "") << "level " << unit["level"] << " plane " << unit["plane"];
          if (unit["faces"] != h_faces(j)) {
            std::cout << " faces " << unit["first_face"] << "+" << unit["faces"];
          }
        }
        std::cout << ")";
      }
      if (c.contains("region_index")) {
        std::cout << " (region index: " << c["region_index"]["groups"].size() << " groups, "
                  << c["region_index"]["chunk_bytes"].size() << " chunks)";
      }
      if (!c["crc_ok"].get<bool>()) std::cout << " CRC MISMATCH";
      std::cout << "\n";
    }
    std::cout << "  levels:\n";
    for (const auto& l : levels) {
      std::cout << "    level " << l["level"] << ": " << l["vertices"] << " vertices, "
                << l["triangles"] << " triangles, ready after " << l["bytes_needed"] << " bytes\n";
    }
    if (status != SWV_OK) std::cout << "  error: " << d.error_message() << "\n";
  }
  std::cout.flush();
  if (status == SWV_OK) return 0;
  if (!json) std::cerr << "semiwave: error: " << d.error_message() << "\n";
  return 2;
}

}  // namespace semiwave::cli
