#include "specs/spec_table.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>

#include "geom/frames.h"
#include "units/units.h"

namespace crashfit::specs {

namespace detail {
// data/nhtsa-inertia.csv, compiled in by cmake/embed.cmake (specs/CMakeLists.txt).
extern const unsigned char kNhtsaInertiaCsv[];
extern const std::size_t kNhtsaInertiaCsvSize;
}  // namespace detail

const std::string_view kColumnNames[kColumns] = {
    "model_year",     "vehicle",      "vehicle_no",  "ipmd_version",  "body_type",   "occupants",
    "ballast_n",      "drive_axle",   "wheelbase_m", "track_front_m", "track_rear_m", "roof_height_m",
    "weight_n",       "mass_kg",      "length_m",    "cg_from_front_axle_m", "cg_height_m", "pitch_kg_m2",
    "roll_kg_m2",     "yaw_kg_m2",    "vin",         "test_date",     "comment"};

namespace {

enum Column : int {
  kModelYear, kVehicle, kVehicleNo, kIpmdVersion, kBodyType, kOccupants, kBallast, kDriveAxle, kWheelbase,
  kTrackFront, kTrackRear, kRoofHeight, kWeight, kMass, kLength, kCgToFrontAxle, kCgHeight, kPitch, kRoll,
  kYaw, kVin, kTestDate, kComment
};

[[noreturn]] void fail(const std::string& file, int line, const std::string& key, const std::string& message) {
  throw InputError({file, line, key}, message);
}

// A field for a message: quoted, control characters escaped, long values cut.
std::string quoted(std::string_view s) { return quote_for_message(s, 60, false); }

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool iequal(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return lower(x) == lower(y); });
}

bool icontains(std::string_view haystack, std::string_view needle) {
  return std::search(haystack.begin(), haystack.end(), needle.begin(), needle.end(),
                     [](char x, char y) { return lower(x) == lower(y); }) != haystack.end();
}

// The shortest text that reads back as x ("1419.8", "2687").
std::string number_text(double x) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), r.ptr);
}

// One line's comma-separated fields; a field in double quotes may hold commas and "" for a quote.
std::vector<std::string> split_fields(std::string_view line, const std::string& file, int line_no) {
  std::vector<std::string> fields;
  std::string field;
  std::size_t i = 0;
  while (true) {
    field.clear();
    const std::size_t start = i;
    while (i < line.size() && line[i] == ' ') ++i;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        field += line[i++];
      }
      if (!closed) {
        fail(file, line_no, "column " + std::to_string(fields.size() + 1),
             "a quoted field is not closed: expected a \" before the end of the line (a field may not span lines)");
      }
      while (i < line.size() && line[i] == ' ') ++i;
      if (i < line.size() && line[i] != ',') {
        fail(file, line_no, "column " + std::to_string(fields.size() + 1),
             "text after a quoted field: expected a comma after the closing \"");
      }
    } else {
      i = start;
      while (i < line.size() && line[i] != ',') field += line[i++];
      field = std::string(trim(field));
    }
    fields.push_back(field);
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return fields;
}

// What a numeric column holds, for messages: its quantity, unit and an example.
struct NumericColumn {
  const char* what;
  const char* example;
  bool zero_allowed;
};

NumericColumn numeric_column(int c) {
  switch (c) {
    case kWheelbase: return {"a length in m", "2.685", false};
    case kTrackFront:
    case kTrackRear: return {"a track width in m", "1.562", false};
    case kRoofHeight: return {"a height in m", "1.44", false};
    case kWeight: return {"a weight in N", "13923", false};
    case kMass: return {"a mass in kg", "1419.8", false};
    case kLength: return {"a length in m", "4.8", false};
    case kCgToFrontAxle: return {"a distance in m (from the front axle back to the CG)", "0.952", true};
    case kCgHeight: return {"a height in m", "0.563", false};
    case kPitch:
    case kRoll:
    case kYaw: return {"a moment of inertia in kg*m^2", "2687", false};
    case kBallast: return {"a ballast in N (or GVWR, GVWR+, Lt Ld, N/A)", "1300", true};
    default: break;
  }
  return {"a number", "1", true};
}

struct Header {
  std::array<int, kColumns> index{};  // field index of each column, -1 when absent
  std::size_t fields = 0;
};

Header read_header(const std::vector<std::string>& names, const std::string& file, int line_no) {
  Header h;
  h.index.fill(-1);
  h.fields = names.size();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    const auto* it = std::find(std::begin(kColumnNames), std::end(kColumnNames), name);
    if (it == std::end(kColumnNames)) {
      std::string allowed;
      for (const auto c : kColumnNames) allowed += (allowed.empty() ? "" : ", ") + std::string(c);
      fail(file, line_no, "header", "unknown column " + quoted(name) + " (column " + std::to_string(i + 1) +
                                        "): expected the columns of data/nhtsa-inertia.csv: " + allowed);
    }
    const auto c = static_cast<std::size_t>(it - std::begin(kColumnNames));
    if (h.index[c] >= 0) {
      fail(file, line_no, "header", "column " + quoted(name) + " appears twice (columns " +
                                        std::to_string(h.index[c] + 1) + " and " + std::to_string(i + 1) + ")");
    }
    h.index[c] = static_cast<int>(i);
  }
  for (const auto required : kRequiredColumns) {
    const auto* it = std::find(std::begin(kColumnNames), std::end(kColumnNames), required);
    if (h.index[static_cast<std::size_t>(it - std::begin(kColumnNames))] < 0) {
      fail(file, line_no, "header", "missing column " + quoted(required) +
                                        " (model_year, vehicle, vehicle_no and body_type are required)");
    }
  }
  return h;
}

// The id rule of scenario ids (scenario.cpp, req_id), so that `spec = "<id>"` can name every entry.
bool valid_id(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

bool not_given(std::string_view f) { return f.empty() || f == "N/A"; }

SpecEntry read_entry(const std::vector<std::string>& fields, const Header& h, const std::string& file, int line_no,
                     std::size_t ordinal) {
  SpecEntry e;
  e.where = {file, line_no, ""};
  auto field = [&](int c) -> std::string_view {
    const int i = h.index[static_cast<std::size_t>(c)];
    return i < 0 ? std::string_view{} : std::string_view(fields[static_cast<std::size_t>(i)]);
  };
  auto key = [&](int c) {
    return std::string(kColumnNames[c]) + " (column " + std::to_string(h.index[static_cast<std::size_t>(c)] + 1) + ")";
  };
  auto integer = [&](int c, int lo, int hi, const char* what, const char* example) {
    const std::string_view f = field(c);
    int x = 0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), x);
    if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size() || x < lo || x > hi) {
      fail(file, line_no, key(c), quoted(f) + " is not " + what + ": expected a whole number from " + std::to_string(lo) +
                                      " to " + std::to_string(hi) + " such as " + example);
    }
    return x;
  };
  auto number = [&](int c) -> std::optional<double> {
    const std::string_view f = field(c);
    if (not_given(f)) return std::nullopt;
    const NumericColumn nc = numeric_column(c);
    double x = 0.0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), x);
    if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(x)) {
      fail(file, line_no, key(c), quoted(f) + " is not a number: expected " + nc.what + " such as " + nc.example +
                                      ", or an empty field where it was not measured");
    }
    if (nc.zero_allowed ? !(x >= 0.0) : !(x > 0.0)) {
      fail(file, line_no, key(c), quoted(f) + " must be " + (nc.zero_allowed ? "zero or positive" : "positive") +
                                      ": expected " + nc.what + " such as " + nc.example);
    }
    return x;
  };

  e.vehicle_no = std::string(field(kVehicleNo));
  if (not_given(e.vehicle_no)) {
    e.id = "row-" + std::to_string(ordinal);
  } else if (valid_id(e.vehicle_no)) {
    e.id = e.vehicle_no;
  } else {
    fail(file, line_no, key(kVehicleNo),
         "vehicle number " + quoted(e.vehicle_no) +
             " is not an id: expected one or more of the characters A-Z, a-z, 0-9, _ and -, such as \"V162\" "
             "(or N/A, or an empty field, for an entry that scenarios name as row-N)");
  }
  e.model_year = integer(kModelYear, 1886, 2200, "a model year", "1988");
  e.vehicle = std::string(field(kVehicle));
  if (e.vehicle.empty()) fail(file, line_no, key(kVehicle), "empty vehicle: expected the make and model such as \"Ford Taurus\"");
  e.body_type = std::string(field(kBodyType));
  if (e.body_type.empty()) fail(file, line_no, key(kBodyType), "empty body type: expected a code such as \"4S\" (N/A where unknown)");
  e.ipmd_version = std::string(field(kIpmdVersion));
  e.drive_axle = std::string(field(kDriveAxle));
  e.vin = std::string(field(kVin));
  e.test_date = std::string(field(kTestDate));
  e.comment = std::string(field(kComment));
  if (h.index[kOccupants] >= 0 && !not_given(field(kOccupants))) {
    e.occupants = integer(kOccupants, 0, 100, "a number of occupants", "1 (or N/A)");
  }
  e.ballast = std::string(field(kBallast));
  if (!e.ballast.empty() && e.ballast != "GVWR" && e.ballast != "GVWR+" && e.ballast != "Lt Ld") e.ballast_N = number(kBallast);
  e.wheelbase_m = number(kWheelbase);
  e.track_front_m = number(kTrackFront);
  e.track_rear_m = number(kTrackRear);
  e.roof_height_m = number(kRoofHeight);
  e.weight_N = number(kWeight);
  e.mass_kg = number(kMass);
  e.length_m = number(kLength);
  e.cg_to_front_axle_m = number(kCgToFrontAxle);
  e.cg_height_m = number(kCgHeight);
  e.pitch_inertia_kgm2 = number(kPitch);
  e.roll_inertia_kgm2 = number(kRoll);
  e.yaw_inertia_kgm2 = number(kYaw);

  // The checks between fields: a transcription error shows as a weight that is not the mass times
  // standard gravity, a CG outside the wheelbase, a wheelbase longer than the vehicle.
  if (e.weight_N && e.mass_kg) {
    const double from_mass = *e.mass_kg * geom::kStandardGravity_mps2;
    if (std::abs(from_mass - *e.weight_N) > 1e-3 * *e.weight_N) {
      std::array<char, 32> pct{};
      std::snprintf(pct.data(), pct.size(), "%.2f", 100.0 * std::abs(from_mass - *e.weight_N) / *e.weight_N);
      fail(file, line_no, key(kMass), "mass_kg " + quoted(field(kMass)) + " and weight_n " + quoted(field(kWeight)) +
                                          " disagree by " + pct.data() +
                                          " %: mass_kg * 9.80665 must equal weight_n within 0.1 % (check both)");
    }
  } else if (e.weight_N) {
    e.mass_kg = *e.weight_N / geom::kStandardGravity_mps2;
  }
  if (e.wheelbase_m && e.cg_to_front_axle_m && *e.cg_to_front_axle_m > *e.wheelbase_m) {
    fail(file, line_no, key(kCgToFrontAxle), "CG outside the wheelbase: cg_from_front_axle_m " +
                                                 quoted(field(kCgToFrontAxle)) + " must not exceed wheelbase_m " +
                                                 quoted(field(kWheelbase)));
  }
  if (e.wheelbase_m && e.length_m && !(*e.wheelbase_m < *e.length_m)) {
    fail(file, line_no, key(kWheelbase), "wheelbase_m " + quoted(field(kWheelbase)) +
                                             " must be shorter than length_m " + quoted(field(kLength)));
  }
  return e;
}

}  // namespace

SpecTable parse_spec_table(std::string_view text, const std::string& file) {
  SpecTable t;
  t.file = file;
  std::optional<Header> header;
  std::map<std::string, int, std::less<>> id_lines;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty()) continue;
    if (line.front() == '#') {
      constexpr std::string_view kSource = "# source:";
      if (t.source.empty() && line.substr(0, kSource.size()) == kSource) t.source = std::string(trim(line.substr(kSource.size())));
      continue;
    }
    const std::vector<std::string> fields = split_fields(line, file, line_no);
    if (!header) {
      header = read_header(fields, file, line_no);
      continue;
    }
    if (fields.size() != header->fields) {
      fail(file, line_no, "", "expected " + std::to_string(header->fields) + " comma-separated fields (the header's), got " +
                                  std::to_string(fields.size()));
    }
    if (t.entries.size() == kMaxEntries) {
      fail(file, line_no, "", "too many entries: at most " + std::to_string(kMaxEntries) +
                                  " allowed (the input limit, docs/scenario-format.md)");
    }
    SpecEntry e = read_entry(fields, *header, file, line_no, t.entries.size() + 1);
    if (const auto it = id_lines.find(e.id); it != id_lines.end()) {
      fail(file, line_no, "vehicle_no", "vehicle number " + quoted(e.id) + " appears twice (lines " +
                                            std::to_string(it->second) + " and " + std::to_string(line_no) +
                                            "): each entry needs its own, since scenarios name entries by it");
    }
    id_lines.emplace(e.id, line_no);
    t.entries.push_back(std::move(e));
  }
  if (!header) {
    fail(file, line_no > 0 ? line_no : 1, "header",
         "no header line: expected the column names of data/nhtsa-inertia.csv, such as \"model_year,vehicle,vehicle_no,body_type,...\"");
  }
  if (t.source.empty()) t.source = file;
  return t;
}

SpecTable load_spec_table(const std::string& path) {
  errno = 0;
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  const std::unique_ptr<std::FILE, Close> f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    const int err = errno;
    fail(path, 0, "", "cannot open the spec table: " + std::string(err != 0 ? std::strerror(err) : "unknown reason"));
  }
  std::string text;
  std::array<char, 65536> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f.get())) > 0) text.append(buf.data(), n);
  if (std::ferror(f.get())) fail(path, 0, "", "cannot read the spec table (is it a directory?)");
  return parse_spec_table(text, path);
}

std::string_view nhtsa_table_text() {
  return {reinterpret_cast<const char*>(detail::kNhtsaInertiaCsv), detail::kNhtsaInertiaCsvSize};
}

const SpecTable& nhtsa_table() {
  static const SpecTable table = parse_spec_table(nhtsa_table_text(), "data/nhtsa-inertia.csv (bundled)");
  return table;
}

const SpecEntry* find_entry(const SpecTable& table, std::string_view id) {
  for (const SpecEntry& e : table.entries) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

std::vector<const SpecEntry*> search(const SpecTable& table, std::string_view text, std::string_view body_type) {
  std::vector<std::string_view> words;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t b = text.find_first_not_of(" \t", i);
    if (b == std::string_view::npos) break;
    const std::size_t e = std::min(text.find_first_of(" \t", b), text.size());
    words.push_back(text.substr(b, e - b));
    i = e;
  }
  std::vector<const SpecEntry*> out;
  for (const SpecEntry& e : table.entries) {
    if (!body_type.empty() && !iequal(e.body_type, body_type)) continue;
    const std::string haystack = std::to_string(e.model_year) + " " + e.vehicle + " " + e.id + " " + e.body_type;
    if (std::all_of(words.begin(), words.end(), [&](std::string_view w) { return icontains(haystack, w); })) out.push_back(&e);
  }
  return out;
}

std::string load_text(const SpecEntry& e) {
  std::string out;
  if (!e.occupants) {
    out = "occupants n/a";
  } else if (*e.occupants == 0) {
    out = "no occupants";
  } else {
    out = std::to_string(*e.occupants) + (*e.occupants == 1 ? " occupant" : " occupants");
  }
  if (e.ballast_N && *e.ballast_N > 0.0) {
    out += ", ballast " + number_text(*e.ballast_N) + " N";
  } else if (e.ballast == "GVWR") {
    out += ", ballast to GVWR";
  } else if (e.ballast == "GVWR+") {
    out += ", ballast above GVWR";
  } else if (e.ballast == "Lt Ld") {
    out += ", light load";
  }
  return out;
}

std::string entry_name(const SpecEntry& e) { return std::to_string(e.model_year) + " " + e.vehicle; }

std::vector<SpecValue> scenario_values(const SpecEntry& e) {
  std::vector<SpecValue> out;
  out.push_back({"name", entry_name(e), {"name"}});
  auto add = [&](const char* key, const std::optional<double>& x, const char* unit, std::vector<std::string> by) {
    if (x) out.push_back({key, number_text(*x) + " " + unit, std::move(by)});
  };
  add("mass", e.mass_kg, "kg", {"mass", "weight", "front_axle_weight", "rear_axle_weight"});
  add("length", e.length_m, "m", {"length"});
  add("wheelbase", e.wheelbase_m, "m", {"wheelbase"});
  add("cg_to_front_axle", e.cg_to_front_axle_m, "m", {"cg_to_front_axle", "front_axle_weight", "rear_axle_weight"});
  add("cg_height", e.cg_height_m, "m", {"cg_height"});
  add("track_front", e.track_front_m, "m", {"track_front"});
  add("track_rear", e.track_rear_m, "m", {"track_rear"});
  add("yaw_inertia", e.yaw_inertia_kgm2, "kg*m^2", {"yaw_inertia"});
  return out;
}

}  // namespace crashfit::specs
