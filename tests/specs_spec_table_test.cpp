// The spec table reader, and the bundled NHTSA table checked row by row against its own
// transcription checksum (weight_n = mass_kg * 9.80665).
#include "specs/spec_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "tests/support/conversions.h"

namespace crashfit::specs {
namespace specs_spec_table_test {

using crashfit::test::kG;

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

// The compiled-in copy is the repository's file, byte for byte.
TEST(NhtsaTable, CompiledInCopyIsTheDataFile) {
  EXPECT_EQ(nhtsa_table_text(), read(std::string(CRASHFIT_SOURCE_DIR) + "/data/nhtsa-inertia.csv"));
}

// The source (renecano/Crash_reconstruction_visualization_system, data/processed/nhtsa/inercia.csv)
// has 495 data rows; 493 give weight and mass, and in every one the mass is the weight over
// standard gravity rounded to 0.1 kg: |m·g − W| <= 0.05 kg · g. A digit lost or changed in either
// column breaks it (the largest deviation is 0.049 kg·g = 0.48 N).
TEST(NhtsaTable, EveryRowPassesTheWeightChecksum) {
  const SpecTable& t = nhtsa_table();
  ASSERT_EQ(t.entries.size(), 495u);
  int checked = 0, without = 0;
  double worst_kg = 0.0;
  for (const SpecEntry& e : t.entries) {
    if (!e.weight_N) {
      EXPECT_FALSE(e.mass_kg) << e.id;
      ++without;
      continue;
    }
    ASSERT_TRUE(e.mass_kg) << e.id;
    const double dev_kg = std::abs(*e.mass_kg - *e.weight_N / kG);
    worst_kg = std::max(worst_kg, dev_kg);
    EXPECT_LE(dev_kg, 0.05 + 1e-9) << e.id << " line " << e.where.line;
    ++checked;
  }
  EXPECT_EQ(checked, 493);
  EXPECT_EQ(without, 2);  // the tilt-table rows of the 1997 Jeep Cherokee and the 1990 Toyota 4Runner
  EXPECT_LT(worst_kg, 0.05);
}

TEST(NhtsaTable, SourceIdsAndColumns) {
  const SpecTable& t = nhtsa_table();
  EXPECT_EQ(t.source, "NHTSA Light Vehicle Inertial Parameter Database (Heydinger et al., SAE 1999-01-1336)");
  std::set<std::string> ids;
  int numbered = 0;
  for (const SpecEntry& e : t.entries) {
    EXPECT_TRUE(ids.insert(e.id).second) << e.id;
    numbered += e.id.rfind("row-", 0) != 0;
  }
  EXPECT_EQ(numbered, 436);  // 59 rows have no vehicle number ("N/A")
  // Counts over the columns, as read from the source: 423 yaw inertias, 254 lengths, 246 with both.
  int yaw = 0, length = 0, both = 0;
  for (const SpecEntry& e : t.entries) {
    yaw += e.yaw_inertia_kgm2.has_value();
    length += e.length_m.has_value();
    both += e.yaw_inertia_kgm2 && e.length_m && e.mass_kg;
  }
  EXPECT_EQ(yaw, 423);
  EXPECT_EQ(length, 254);
  EXPECT_EQ(both, 246);
}

// The 1988 Ford Taurus V162, field by field as the source prints it.
TEST(NhtsaTable, TaurusV162) {
  const SpecEntry* e = find_entry(nhtsa_table(), "V162");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->model_year, 1988);
  EXPECT_EQ(e->vehicle, "Ford Taurus");
  EXPECT_EQ(e->body_type, "4S");
  EXPECT_EQ(e->occupants, 0);
  EXPECT_EQ(e->ballast_N, 0.0);
  EXPECT_EQ(e->wheelbase_m, 2.685);
  EXPECT_EQ(e->track_front_m, 1.562);
  EXPECT_EQ(e->track_rear_m, 1.53);
  EXPECT_EQ(e->weight_N, 13923.0);
  EXPECT_EQ(e->mass_kg, 1419.8);
  EXPECT_EQ(e->length_m, 4.8);
  EXPECT_EQ(e->cg_to_front_axle_m, 0.952);
  EXPECT_EQ(e->cg_height_m, 0.563);
  EXPECT_EQ(e->pitch_inertia_kgm2, 2553.0);
  EXPECT_EQ(e->roll_inertia_kgm2, 573.0);
  EXPECT_EQ(e->yaw_inertia_kgm2, 2687.0);
  EXPECT_EQ(e->vin, "1FABP52U1JG125959");
  EXPECT_EQ(load_text(*e), "no occupants");
}

TEST(NhtsaTable, LoadsAreDistinctEntries) {
  const SpecTable& t = nhtsa_table();
  // The 1998 Chevrolet Astro: driver only (492), at GVWR with 7 occupants and 1300 N (493), and with
  // the rollover-test outriggers (491).
  const SpecEntry* gvwr = find_entry(t, "493");
  ASSERT_NE(gvwr, nullptr);
  EXPECT_EQ(load_text(*gvwr), "7 occupants, ballast 1300 N");
  EXPECT_EQ(gvwr->comment, "GVWR");
  EXPECT_EQ(load_text(*find_entry(t, "V139C")), "occupants n/a, ballast to GVWR");
  EXPECT_EQ(load_text(*find_entry(t, "V139B")), "occupants n/a, light load");
  EXPECT_EQ(load_text(*find_entry(t, "V129C")), "occupants n/a, ballast above GVWR");
  EXPECT_EQ(find_entry(t, "491")->comment, "VRTC Outriggers");
  // A quoted comment with doubled quotes and a comma inside.
  EXPECT_EQ(find_entry(t, "V331E")->comment, "\"Cargo version\" (bench seats removed)");
  EXPECT_EQ(find_entry(t, "V392")->comment, "Baseline K25 model, 3.0 V6 engine");
  // "Ford Aerostar, long" is a quoted vehicle name.
  EXPECT_EQ(find_entry(t, "T518")->vehicle, "Ford Aerostar, long");
}

TEST(Search, MatchesEveryWordAndTheBodyType) {
  const SpecTable& t = nhtsa_table();
  std::vector<std::string> ids;
  for (const SpecEntry* e : search(t, "taurus", "")) ids.push_back(e->id);
  EXPECT_EQ(ids, (std::vector<std::string>{"V162", "V336", "T509"}));
  EXPECT_EQ(search(t, "1992 TAURUS", "").size(), 1u);
  EXPECT_EQ(search(t, "Taurus", "PU").size(), 0u);
  EXPECT_EQ(search(t, "", "").size(), 495u);
  EXPECT_EQ(search(t, "", "2c").size(), 15u);  // the 15 coupes, counted in the source
  EXPECT_EQ(search(t, "Taurus Tempo", "").size(), 0u);
}

TEST(ScenarioValues, TextsReadBackAsTheTablesValues) {
  const std::vector<SpecValue> v = scenario_values(*find_entry(nhtsa_table(), "V162"));
  std::vector<std::string> keys, texts;
  for (const auto& x : v) {
    keys.push_back(x.key);
    texts.push_back(x.text);
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "mass", "length", "wheelbase", "cg_to_front_axle", "cg_height",
                                            "track_front", "track_rear", "yaw_inertia"}));
  EXPECT_EQ(texts, (std::vector<std::string>{"1988 Ford Taurus", "1419.8 kg", "4.8 m", "2.685 m", "0.952 m", "0.563 m",
                                             "1.562 m", "1.53 m", "2687 kg*m^2"}));
  EXPECT_EQ(v[1].overridden_by, (std::vector<std::string>{"mass", "weight", "front_axle_weight", "rear_axle_weight"}));
  // A tilt-table row (no length, no yaw inertia, no CG height) gives only what was measured.
  const auto tt = scenario_values(*find_entry(nhtsa_table(), "row-2"));
  EXPECT_EQ(tt.size(), 6u);  // name, mass, wheelbase, cg_to_front_axle, track_front, track_rear
}

// A user's table: any column order, the required columns only, quoted fields, comments.
TEST(UserTable, OwnColumnsInAnyOrder) {
  const SpecTable t = parse_spec_table(
      "# source: our fleet measurements, 2024\n"
      "vehicle_no,body_type,vehicle,model_year,mass_kg,yaw_kg_m2\n"
      "\n"
      "F-1,4S,\"Acme, Sedan\",2021,1500.5,2800\n"
      "N/A,PU,Acme Truck,2020,,\n",
      "fleet.csv");
  EXPECT_EQ(t.source, "our fleet measurements, 2024");
  ASSERT_EQ(t.entries.size(), 2u);
  EXPECT_EQ(t.entries[0].id, "F-1");
  EXPECT_EQ(t.entries[0].vehicle, "Acme, Sedan");
  EXPECT_EQ(t.entries[0].mass_kg, 1500.5);
  EXPECT_EQ(t.entries[0].where.line, 4);
  EXPECT_FALSE(t.entries[0].length_m);
  EXPECT_EQ(t.entries[1].id, "row-2");
  EXPECT_FALSE(t.entries[1].mass_kg);
  // Without a source line the file names the source.
  EXPECT_EQ(parse_spec_table("model_year,vehicle,vehicle_no,body_type\n", "mine.csv").source, "mine.csv");
}

struct BadTable {
  const char* name;
  std::string text;
  std::string message;  // what what() must contain
};

class UserTableBadInput : public ::testing::TestWithParam<BadTable> {};

TEST_P(UserTableBadInput, NamesFileLineColumnValueAndUnit) {
  try {
    parse_spec_table(GetParam().text, "t.csv");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

const std::string kHead = "model_year,vehicle,vehicle_no,body_type,wheelbase_m,length_m,mass_kg,weight_n\n";
INSTANTIATE_TEST_SUITE_P(
    Cases, UserTableBadInput,
    ::testing::Values(
        BadTable{"field_count", kHead + "1988,Ford Taurus,V1,4S,2,685,4.8,1419.8,13923\n",
                 "t.csv:2: expected 8 comma-separated fields (the header's), got 9"},
        BadTable{"comma_decimal", kHead + "1988,Ford Taurus,V1,4S,\"2,685\",4.8,1419.8,13923\n",
                 "t.csv:2: wheelbase_m (column 5): \"2,685\" is not a number: expected a length in m such as 2.685"},
        BadTable{"negative", kHead + "1988,Ford Taurus,V1,4S,2.685,-4.8,1419.8,13923\n",
                 "t.csv:2: length_m (column 6): \"-4.8\" must be positive: expected a length in m"},
        BadTable{"checksum", kHead + "1988,Ford Taurus,V1,4S,2.685,4.8,1491.8,13923\n",
                 "t.csv:2: mass_kg (column 7): mass_kg \"1491.8\" and weight_n \"13923\" disagree by 5.07 %"},
        BadTable{"wheelbase", kHead + "1988,Ford Taurus,V1,4S,4.9,4.8,1419.8,13923\n",
                 "wheelbase_m \"4.9\" must be shorter than length_m \"4.8\""},
        BadTable{"year", kHead + "88a,Ford Taurus,V1,4S,2.685,4.8,1419.8,13923\n",
                 "t.csv:2: model_year (column 1): \"88a\" is not a model year"},
        BadTable{"duplicate", kHead + "1988,A,V1,4S,,,,\n1988,B,V1,4S,,,,\n",
                 "t.csv:3: vehicle_no: vehicle number \"V1\" appears twice (lines 2 and 3)"},
        BadTable{"bad_id", kHead + "1988,A,V 1,4S,,,,\n", "vehicle number \"V 1\" is not an id"},
        BadTable{"unknown_column", "model_year,vehicle,vehicle_no,body_type,wheelbase\n",
                 "t.csv:1: header: unknown column \"wheelbase\" (column 5)"},
        BadTable{"twice", "model_year,vehicle,vehicle_no,body_type,vehicle\n",
                 "column \"vehicle\" appears twice (columns 2 and 5)"},
        BadTable{"missing_required", "model_year,vehicle,body_type\n", "missing column \"vehicle_no\""},
        BadTable{"unclosed", kHead + "1988,\"Ford Taurus,V1,4S,,,,\n", "t.csv:2: column 2: a quoted field is not closed"},
        BadTable{"empty", "# only a comment\n", "no header line"}),
    [](const auto& info) { return std::string(info.param.name); });

// The input limit (docs/scenario-format.md, "Limits"): entry 100001 is refused at its line.
TEST(UserTable, EntryLimit) {
  std::string text = "model_year,vehicle,vehicle_no,body_type\n";
  for (std::size_t i = 0; i <= kMaxEntries; ++i) text += "2000,A,V" + std::to_string(i) + ",4S\n";
  try {
    parse_spec_table(text, "big.csv");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "big.csv:100002: too many entries: at most 100000 allowed (the input limit, "
                                     "docs/scenario-format.md)");
  }
}

TEST(UserTable, MissingFileIsInputError) {
  try {
    load_spec_table("/nonexistent/dir/table.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/table.csv: cannot open the spec table: No such file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace specs_spec_table_test
}  // namespace crashfit::specs
