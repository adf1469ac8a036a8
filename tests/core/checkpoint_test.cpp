#include "core/checkpoint.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "core/genomes/real_vector.hpp"
#include "core/json_io.hpp"
#include "core/rng.hpp"

namespace gnp {
namespace {

std::filesystem::path fresh(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("gnp_ckpt_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

nlohmann::json doc(int generation) {
  return {{"format", checkpoint_format_name},
          {"version", checkpoint_format_version},
          {"config_sha256", "abc"},
          {"generation", generation}};
}

TEST(Checkpoint, FileNamesSortByGeneration) {
  EXPECT_EQ(checkpoint_file_name(42, "json"), "gen-000042.json");
  const auto d = fresh("names");
  for (int g : {3, 12, 1})
    write_checkpoint_document(d, g, doc(g), {100, 0, "json"});
  std::ofstream(d / "notes.txt") << "x";
  const auto all = list_checkpoints(d);
  ASSERT_EQ(all.size(), 3U);
  EXPECT_EQ(all[0].first, 1U);
  EXPECT_EQ(all[2].first, 12U);
}

TEST(Checkpoint, TruncatedFileIsCorrupt) {
  const auto d = fresh("truncated");
  write_checkpoint_document(d, 0, doc(0), {3, 0, "json"});
  const auto file = d / "gen-000000.json";
  const auto size = std::filesystem::file_size(file);
  std::filesystem::resize_file(file, size / 2);
  EXPECT_THROW(read_checkpoint_document(file, "abc"), corrupt_checkpoint);
}

TEST(Checkpoint, WrongVersionAndHashAreRefusedNamingTheField) {
  const auto d = fresh("version");
  auto bad = doc(0);
  bad["version"] = 999;
  write_checkpoint_document(d, 0, bad, {3, 0, "json"});
  try {
    read_checkpoint_document(d / "gen-000000.json", "abc");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("gen-000000.json: version"), std::string::npos);
  }
  write_checkpoint_document(d, 1, doc(1), {3, 0, "json"});
  try {
    read_checkpoint_document(d / "gen-000001.json", "def");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("gen-000001.json: config_sha256"), std::string::npos);
  }
}

TEST(JsonWriter, WritesTheBytesOfDump) {
  const nlohmann::json expected = {
      {"a", nlohmann::json::array()},
      {"b", nlohmann::json::object()},
      {"c", {1, -2, 0}},
      {"d", {{"x", true}, {"y", false}, {"z", nullptr}}},
      {"e", {0.1, -0.0, 0.0, 1.0, 1e21, 1e-7, 123456.789, -5e-324, 1.7976931348623157e308}},
      {"f", {std::numeric_limits<std::uint64_t>::max(), std::numeric_limits<std::int64_t>::min()}},
      {"g", {"plain", "quote \" and \\", "tab\tnew\nline\x01", "caf\xc3\xa9", "\x7f", ""}},
      {"h", nullptr}};
  std::string text;
  json_writer w(text);
  w.begin_object();
  w.key("a");
  w.begin_array();
  w.end_array();
  w.key("b");
  w.begin_object();
  w.end_object();
  w.key("c");
  w.begin_array();
  w.number(1U);
  w.number(-2);
  w.number(std::size_t{0});
  w.end_array();
  w.key("d");
  w.begin_object();
  w.key("x");
  w.boolean(true);
  w.key("y");
  w.boolean(false);
  w.key("z");
  w.null();
  w.end_object();
  w.key("e");
  w.begin_array();
  for (const auto& x : expected.at("e"))
    w.number(x.get<double>());
  w.end_array();
  w.key("f");
  w.begin_array();
  w.number(std::numeric_limits<std::uint64_t>::max());
  w.number(std::numeric_limits<std::int64_t>::min());
  w.end_array();
  w.key("g");
  w.begin_array();
  for (const auto& x : expected.at("g"))
    w.string(x.get<std::string>());
  w.end_array();
  w.key("h");
  w.document(nullptr);
  w.end_object();
  EXPECT_EQ(text, expected.dump());
}

TEST(JsonWriter, DoublesMatchDumpAndRoundTrip) {
  rng r = rng::stream(7, {tag("json_writer")});
  for (int i = 0; i < 20000; ++i) {
    // Arbitrary bit patterns cover every exponent; a few non-finite ones become null.
    const double x = std::bit_cast<double>(r.next());
    std::string text;
    json_writer w(text);
    w.number(x);
    ASSERT_EQ(text, nlohmann::json(x).dump()) << i;
    if (std::isfinite(x)) {
      const double back = nlohmann::json::parse(text).get<double>();
      ASSERT_EQ(std::memcmp(&back, &x, sizeof x), 0) << text;
    }
  }
  std::string text;
  json_writer w(text);
  w.number(std::numeric_limits<double>::quiet_NaN());
  w.number(-std::numeric_limits<double>::infinity());
  EXPECT_EQ(text, "null,null");
}

engine_state<real_vector> sample_state() {
  engine_state<real_vector> s;
  s.seed = 11;
  s.config = {{"seed", 11}, {"checkpoint", {{"format", "json"}}}, {"name", "t\u00e9st"}};
  s.config_hash = "0123abcd";
  s.generation = 4;
  s.evaluations = 1234;
  s.next_id = 77;
  for (std::uint64_t i = 0; i < 5; ++i) {
    individual<real_vector> ind;
    ind.genome.values = {0.1 * static_cast<double>(i), -1.0 / 3.0, 1e-300};
    ind.id = 70 + i;
    ind.parents = {i, i + 1};
    ind.birth_generation = i;
    ind.evaluations = i % 2;
    ind.evaluated = i % 2 == 1;
    if (ind.evaluated) {
      ind.fitness = -0.5 * static_cast<double>(i);
      ind.objectives = {0.5, std::numeric_limits<double>::quiet_NaN()};
    }
    s.pop.push_back(ind);
  }
  s.best = s.pop[3];
  generation_stats h;
  h.generation = 3;
  h.best = 0.25;
  s.last_stats = h;
  s.stats_csv_bytes = 4321;
  s.problem_state = {{"tables", {1, 2, 3}}};
  return s;
}

TEST(Checkpoint, TextEqualsTheDocument) {
  const engine_state<real_vector> s = sample_state();
  const nlohmann::json timing = {{"elapsed_seconds", 1.5}};
  std::string text;
  append_checkpoint_text(text, s, 2, timing);
  EXPECT_EQ(text, make_checkpoint(s, 2, timing).dump());
  // The same bytes from the kept text of the run's constants.
  const checkpoint_constants constants{s.config.dump(), s.problem_state.dump()};
  std::string from_constants;
  append_checkpoint_text(from_constants, s, 2, timing, &constants);
  EXPECT_EQ(from_constants, text);
  // Encoding seals the text: the placeholder becomes the checksum, nothing else changes.
  std::string encoded = "old content";
  encode_checkpoint(encoded, s, 2, timing, "json");
  nlohmann::json sealed = nlohmann::json::parse(encoded);
  const std::string checksum = sealed.at(checkpoint_checksum_key).get<std::string>();
  EXPECT_NE(checksum, checkpoint_checksum_placeholder());
  sealed[checkpoint_checksum_key] = checkpoint_checksum_placeholder();
  EXPECT_EQ(sealed.dump() + "\n", text + "\n");
  EXPECT_EQ(encoded.size(), text.size() + 1);
  encode_checkpoint(encoded, s, 2, timing, "cbor");
  nlohmann::json from_cbor = nlohmann::json::from_cbor(encoded);
  // The CBOR file has a checksum of its own bytes.
  from_cbor[checkpoint_checksum_key] = checkpoint_checksum_placeholder();
  EXPECT_EQ(from_cbor, nlohmann::json::parse(text));

  // With no best yet.
  engine_state<real_vector> t = sample_state();
  t.best.reset();
  text.clear();
  append_checkpoint_text(text, t, 0, timing);
  EXPECT_EQ(text, make_checkpoint(t, 0, timing).dump());
}

std::string cbor_of(const nlohmann::json& j) {
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(j);
  return {bytes.begin(), bytes.end()};
}

TEST(Checkpoint, CborWrittenDirectlyEqualsTheDocumentsEncoding) {
  engine_state<real_vector> s = sample_state();
  // Every integer head size and both float widths, negative numbers, infinities.
  s.pop[0].genome.values = {0.5, -2.25, 1e-300, 3.4e38, -7.0, 0.1};
  s.pop[1].genome.values = {std::numeric_limits<double>::infinity(), -0.0};
  s.pop[2].id = 0xFFFFFFFFFFULL;
  s.pop[3].parents = {0x17, 0x18, 0xFF, 0x100, 0xFFFF, 0x10000, 0xFFFFFFFFULL, 0x100000000ULL};
  s.counters = {{"hill_climb.attempts", 300}, {"hill_climb.kept", 2}};
  const nlohmann::json timing = {{"elapsed_seconds", 1.5}, {"stage_seconds", {{"vary", 0.25}}}};
  std::string direct;
  cbor_writer w(direct);
  write_checkpoint(w, s, 2, timing);
  EXPECT_EQ(direct, cbor_of(make_checkpoint(s, 2, timing)));
  // The same bytes from the kept encoding of the run's constants.
  const checkpoint_constants constants = encode_checkpoint_constants(s, "cbor");
  std::string from_constants;
  cbor_writer wc(from_constants);
  write_checkpoint(wc, s, 2, timing, &constants);
  EXPECT_EQ(from_constants, direct);
}

TEST(Checkpoint, TextRestoresTheSameState) {
  const engine_state<real_vector> s = sample_state();
  const auto d = fresh("restore");
  std::string written;
  encode_checkpoint(written, s, 2, {}, "json");
  write_checkpoint_file(d, s.generation, written, {3, 0, "json"});
  const nlohmann::json doc = read_checkpoint_document(d / "gen-000004.json", "0123abcd");
  engine_state<real_vector> back;
  back.population_size = s.pop.size();
  EXPECT_EQ(restore_checkpoint(doc, back), 2U);
  ASSERT_EQ(back.pop.size(), s.pop.size());
  for (std::size_t i = 0; i < s.pop.size(); ++i) {
    EXPECT_EQ(back.pop[i].genome, s.pop[i].genome);
    EXPECT_EQ(back.pop[i].id, s.pop[i].id);
    EXPECT_EQ(back.pop[i].parents, s.pop[i].parents);
  }
  ASSERT_TRUE(back.best.has_value());
  EXPECT_EQ(back.best->genome, s.best->genome);
  // A state restored from the text writes the same text again.
  back.config = s.config;
  back.config_hash = s.config_hash;
  back.seed = s.seed;
  std::string again;
  encode_checkpoint(again, back, 2, {}, "json");
  EXPECT_EQ(again, written);
}

TEST(Checkpoint, Version1HistoryStillResumesAndImpliesItsStatsCsv) {
  engine_state<real_vector> s = sample_state();
  nlohmann::json doc = make_checkpoint(s, 2, {});
  EXPECT_FALSE(doc.contains("history"));
  // What a version 1 checkpoint held in place of the length of stats.csv.
  generation_stats g0, g1;
  g0.generation = 0;
  g1.generation = 1;
  g1.best = 0.5;
  doc.erase("last_stats");
  doc.erase("stats_csv_bytes");
  doc["version"] = 1;
  doc["history"] = {g0, g1};
  const auto d = fresh("v1");
  write_checkpoint_document(d, s.generation, doc, {3, 0, "json"});
  const nlohmann::json back_doc = read_checkpoint_document(d / "gen-000004.json", "0123abcd");
  engine_state<real_vector> back;
  back.population_size = s.pop.size();
  std::string csv;
  EXPECT_EQ(restore_checkpoint(back_doc, back, &csv), 2U);
  EXPECT_EQ(csv, stats_csv_header() + stats_csv_row(g0) + stats_csv_row(g1));
  EXPECT_EQ(back.stats_csv_bytes, csv.size());
  ASSERT_TRUE(back.last_stats.has_value());
  EXPECT_EQ(back.last_stats->best, 0.5);
}

TEST(Checkpoint, StatsCsvIsCutBackToTheCheckpointAndAForeignOneRefused) {
  const auto d = fresh("stats");
  const auto file = d / "stats.csv";
  const std::string head = "generation,x\n0,1\n", row = "1,2\n";
  write_file_atomic(file, head + row + "2,3\n3,4\n");
  cut_stats_csv(file, head.size() + row.size(), 1, row);
  EXPECT_EQ(read_text_file(file), head + row);
  // Already the right length: left as it is.
  cut_stats_csv(file, head.size() + row.size(), 1, row);
  EXPECT_EQ(read_text_file(file), head + row);
  try {
    cut_stats_csv(file, head.size() + row.size() + 10, 2, "2,3\n");
    FAIL() << "a shorter file";
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), file.string());
    EXPECT_NE(e.detail().find("needs its first"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cut_stats_csv(file, head.size() + row.size(), 1, "1,9\n"), input_error);
  EXPECT_THROW(cut_stats_csv(d / "missing.csv", 5, 1, "1,2\n"), input_error);
}

}  // namespace
}  // namespace gnp
