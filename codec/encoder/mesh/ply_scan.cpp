// Structure scan of PLY files (ASCII and binary): header, then one walk over every element
// record, checking sizes, counts, coordinates and face indices; keeps x, y, z as double.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "codec/encoder/mesh/format_scan.h"
#include "codec/encoder/mesh/scan_util.h"

namespace semiwave::mesh_internal {
namespace {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool parse_type(std::string_view name, PlyType* type) {
  static const struct {
    const char* name;
    PlyType type;
  } kTypes[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& t : kTypes) {
    if (name == t.name) {
      *type = t.type;
      return true;
    }
  }
  return false;
}

size_t type_size(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 1;
}

template <typename T>
T load(const char* p, bool big_endian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (big_endian) std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

double load_value(PlyType type, const char* p, bool big_endian) {
  switch (type) {
    case PlyType::kInt8:
      return load<int8_t>(p, big_endian);
    case PlyType::kUint8:
      return load<uint8_t>(p, big_endian);
    case PlyType::kInt16:
      return load<int16_t>(p, big_endian);
    case PlyType::kUint16:
      return load<uint16_t>(p, big_endian);
    case PlyType::kInt32:
      return load<int32_t>(p, big_endian);
    case PlyType::kUint32:
      return load<uint32_t>(p, big_endian);
    case PlyType::kFloat32:
      return load<float>(p, big_endian);
    case PlyType::kFloat64:
      return load<double>(p, big_endian);
  }
  return 0.0;
}

struct Property {
  std::string name;
  PlyType type = PlyType::kUint8;  // the items' type for a list
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
  int coordinate = -1;  // 0, 1, 2 for the vertex element's x, y, z
  bool is_face_indices = false;
  bool is_strip_indices = false;  // tristrips' vertex_indices: strips separated by -1
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Encoding { kAscii, kBinaryLittle, kBinaryBig };

struct Header {
  Encoding encoding = Encoding::kAscii;
  std::vector<Element> elements;
  size_t data_offset = 0;
  size_t lines = 0;
};

Result<Header> parse_header(std::string_view bytes, const std::string& path) {
  LineCursor cursor(bytes);
  std::string_view line;
  std::vector<std::string_view> tokens;
  if (!cursor.next(&line) || line != "ply") {
    return malformed(path, "not a PLY file (it does not start with the 'ply' magic line)");
  }
  Header header;
  bool have_format = false;
  while (true) {
    if (!cursor.next(&line)) return malformed(path, "truncated PLY header (no 'end_header')");
    split_tokens(line, &tokens);
    const std::string where = "PLY header line " + std::to_string(cursor.line_number()) + ": ";
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info") continue;
    if (tokens[0] == "end_header") break;
    if (tokens[0] == "format" && tokens.size() >= 2) {
      if (tokens[1] == "ascii") {
        header.encoding = Encoding::kAscii;
      } else if (tokens[1] == "binary_little_endian") {
        header.encoding = Encoding::kBinaryLittle;
      } else if (tokens[1] == "binary_big_endian") {
        header.encoding = Encoding::kBinaryBig;
      } else {
        return malformed(path, where + "unknown format " + quoted(tokens[1]));
      }
      have_format = true;
    } else if (tokens[0] == "element" && tokens.size() == 3) {
      Element element;
      element.name = std::string(tokens[1]);
      int64_t count = 0;
      if (!parse_int(tokens[2], &count) || count < 0) {
        return malformed(path, where + "bad element count " + quoted(tokens[2]));
      }
      element.count = static_cast<uint64_t>(count);
      header.elements.push_back(std::move(element));
    } else if (tokens[0] == "property" && !header.elements.empty()) {
      Element& element = header.elements.back();
      Property property;
      bool ok = false;
      if (tokens.size() == 5 && tokens[1] == "list") {
        property.is_list = true;
        ok = parse_type(tokens[2], &property.count_type) && parse_type(tokens[3], &property.type);
        property.name = std::string(tokens[4]);
      } else if (tokens.size() == 3) {
        ok = parse_type(tokens[1], &property.type);
        property.name = std::string(tokens[2]);
      }
      if (!ok) return malformed(path, where + "cannot parse " + quoted(line));
      if (element.name == "vertex" && !property.is_list && property.name.size() == 1 &&
          property.name[0] >= 'x' && property.name[0] <= 'z') {
        property.coordinate = property.name[0] - 'x';
      }
      property.is_face_indices =
          element.name == "face" && property.is_list &&
          (property.name == "vertex_indices" || property.name == "vertex_index");
      property.is_strip_indices =
          element.name == "tristrips" && property.is_list && property.name == "vertex_indices";
      element.properties.push_back(std::move(property));
    } else {
      return malformed(path, where + "unexpected " + quoted(line));
    }
  }
  if (!have_format) return malformed(path, "PLY header has no 'format' line");
  header.data_offset = cursor.offset();
  header.lines = cursor.line_number();
  return header;
}

// Reads the data section value by value, binary or ASCII, remembering where it is.
class ValueReader {
 public:
  ValueReader(std::string_view data, Encoding encoding, size_t first_line)
      : data_(data), encoding_(encoding), line_(first_line + 1) {}

  // False at the end of the data (or, in ASCII, on a token that is not a number).
  bool read(PlyType type, double* value, std::string_view* token) {
    if (encoding_ != Encoding::kAscii) {
      const size_t size = type_size(type);
      if (data_.size() - pos_ < size) return false;
      *value = load_value(type, data_.data() + pos_, encoding_ == Encoding::kBinaryBig);
      pos_ += size;
      return true;
    }
    while (pos_ < data_.size() && std::strchr(" \t\r\n", data_[pos_]) != nullptr) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const size_t start = pos_;
    while (pos_ < data_.size() && std::strchr(" \t\r\n", data_[pos_]) == nullptr) ++pos_;
    *token = data_.substr(start, pos_ - start);
    return !token->empty() && parse_double(*token, value);
  }
  bool at_end() const { return pos_ >= data_.size(); }
  std::string where() const {
    return encoding_ == Encoding::kAscii ? "line " + std::to_string(line_)
                                         : "byte " + std::to_string(pos_);
  }

 private:
  std::string_view data_;
  Encoding encoding_;
  size_t pos_ = 0;
  size_t line_;
};

}  // namespace

Result<FileScan> scan_ply(std::string_view bytes, const std::string& path) {
  Result<Header> parsed = parse_header(bytes, path);
  if (!parsed.is_ok()) return parsed.status();
  const Header& header = parsed.value();
  const bool binary = header.encoding != Encoding::kAscii;
  const std::string data_kind = binary ? "binary PLY" : "ASCII PLY";
  const std::string_view data = bytes.substr(header.data_offset);

  FileScan scan;
  const Element* vertex_element = nullptr;
  for (const Element& element : header.elements) {
    if (element.name == "vertex") vertex_element = &element;
    // Every record takes at least a byte (binary) or two (ASCII): bounds the allocations.
    if (element.count > data.size()) {
      return malformed(path, "truncated " + data_kind + ": the header declares " +
                                 std::to_string(element.count) + " " + element.name +
                                 " records, more than the " + std::to_string(data.size()) +
                                 " bytes of data can hold");
    }
  }
  if (vertex_element == nullptr) return malformed(path, "PLY header has no vertex element");
  int coordinates_found = 0;
  for (const Property& p : vertex_element->properties) coordinates_found += p.coordinate >= 0;
  if (coordinates_found != 3) {
    return malformed(path, "the PLY vertex element lacks scalar x, y and z properties");
  }
  scan.vertex_count_known = true;
  scan.vertex_count = vertex_element->count;
  scan.exact_positions = true;
  scan.positions.resize(scan.vertex_count);

  // CGAL's reader takes int32 / uint32 face lists only: keep the faces of 8- and 16-bit ones.
  for (const Element& element : header.elements) {
    for (const Property& p : element.properties) {
      if (p.is_face_indices && p.type != PlyType::kInt32 && p.type != PlyType::kUint32) {
        scan.narrow_face_indices = true;
      }
    }
  }
  // A binary file's values are read exactly as CGAL reads them (the declared types widened to
  // double), so with one face index list its faces and positions are the whole file: read_mesh
  // then parses it once. ASCII floats are not (CGAL reads a float property as a float).
  size_t face_index_lists = 0;
  for (const Element& element : header.elements) {
    for (const Property& p : element.properties) face_index_lists += p.is_face_indices ? 1 : 0;
  }
  scan.complete_soup = header.encoding != Encoding::kAscii && face_index_lists <= 1;
  const bool keep_faces = scan.narrow_face_indices || scan.complete_soup;
  ValueReader reader(data, header.encoding, header.lines);
  for (const Element& element : header.elements) {
    const bool is_vertex = &element == vertex_element;
    for (uint64_t r = 0; r < element.count; ++r) {
      const std::string record = element.name + " " + std::to_string(r);
      auto cut_off = [&]() {
        return malformed(path, "truncated " + data_kind + ": " + record + " of " +
                                   std::to_string(element.count) + " is cut off at " +
                                   reader.where());
      };
      for (const Property& property : element.properties) {
        double value = 0.0;
        std::string_view token;
        if (!property.is_list) {
          if (!reader.read(property.type, &value, &token)) {
            if (binary || reader.at_end()) return cut_off();
            return malformed(
                path, reader.where() + ": " + record + ": " + quoted(token) + " is not a number");
          }
          if (is_vertex && property.coordinate >= 0) {
            if (!std::isfinite(value)) {
              return malformed(path, "vertex " + std::to_string(r) + " (" + reader.where() +
                                         ") has a non-finite coordinate " + property.name);
            }
            scan.positions[r][property.coordinate] = value;
          }
          continue;
        }
        if (!reader.read(property.count_type, &value, &token)) return cut_off();
        if (value < 0 || value != std::floor(value) || value > 1e9) {
          return malformed(path, reader.where() + ": " + record + " has a bad list length");
        }
        const auto n = static_cast<uint64_t>(value);
        if (property.is_face_indices && n < 3) {
          return malformed(path, "face " + std::to_string(r) + " (" + reader.where() + ") has " +
                                     std::to_string(n) + " corners (at least 3 needed)");
        }
        std::vector<int64_t> strip;
        const auto end_strip = [&]() {
          for (size_t k = 0; k + 2 < strip.size(); ++k) {
            const size_t a = k % 2 == 0 ? k : k + 1, b = k % 2 == 0 ? k + 1 : k;
            scan.strip_triangles.insert(scan.strip_triangles.end(),
                                        {strip[a], strip[b], strip[k + 2]});
          }
          strip.clear();
        };
        for (uint64_t k = 0; k < n; ++k) {
          if (!reader.read(property.type, &value, &token)) return cut_off();
          if (property.is_strip_indices) {
            if (value == -1) {
              end_strip();
              continue;
            }
            if (value < 0 || value >= scan.vertex_count) {
              return malformed(path, "tristrips " + std::to_string(r) + " (" + reader.where() +
                                         ") refers to vertex " +
                                         std::to_string(static_cast<int64_t>(value)) +
                                         ", but the file has " + std::to_string(scan.vertex_count) +
                                         " vertices");
            }
            strip.push_back(static_cast<int64_t>(value));
            continue;
          }
          if (property.is_face_indices && (value < 0 || value >= scan.vertex_count)) {
            return malformed(
                path, "face " + std::to_string(r) + " (" + reader.where() + ") refers to vertex " +
                          std::to_string(static_cast<int64_t>(value)) + ", but the file has " +
                          std::to_string(scan.vertex_count) + " vertices");
          }
          if (property.is_face_indices && keep_faces) {
            scan.faces.indices.push_back(static_cast<int64_t>(value));
          }
        }
        if (property.is_face_indices && keep_faces) {
          scan.faces.offsets.push_back(scan.faces.indices.size());
        }
        end_strip();
      }
    }
    if (element.name == "face" &&
        std::any_of(element.properties.begin(), element.properties.end(),
                    [](const Property& p) { return p.is_face_indices; })) {
      scan.polygon_count_known = true;
      scan.polygon_count = element.count;
    }
  }
  // No face element: CGAL's reader must deliver no faces either (a point set).
  scan.polygon_count_known = true;
  return scan;
}

}  // namespace semiwave::mesh_internal
