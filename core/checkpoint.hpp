#pragma once
// Checkpoints: one document per generation, `RUN/checkpoints/gen-NNNNNN.json` (or `.cbor`).
//
// A checkpoint holds the format name and version, the full resolved config and the SHA-256 of
// its identity, the generation, the evaluation count, the seed, the population, the best so far,
// the newest statistics row and the length of stats.csv, the problem's state (trained node
// tables) and a `timing` object. The history itself is stats.csv, which only grows by appending
// and is flushed to the disk before each checkpoint that refers to it, so a checkpoint's size
// does not grow with the run.
// Everything but `timing` is a deterministic function of the config and the seed.
//
// Files are written atomically; after each write the last `keep_last` and every `keep_every`-th
// are kept. Reading refuses a wrong format name or version and a config hash mismatch with an
// `input_error` naming the file and the field; a document that does not parse or lacks a field
// is reported as `corrupt_checkpoint`, so resume can skip it and fall back to an older one.
//
// Since format version 3 a checkpoint carries `content_sha256`, the SHA-256 of the file's bytes
// with that value written as 64 zeros and without the value of `timing` (`seal_checkpoint`), so
// two runs that computed the same write the same checksum. Reading recomputes it: a file changed
// after it was written (a flipped digit of a gene, an edited fitness or generation) is reported
// as corrupt, set aside and an older checkpoint used, as for a truncated one. The checksum
// guards against accidents and edits by hand, not against someone who recomputes it.
//
// A checkpoint is written straight from the state (`write_checkpoint`, as JSON text or CBOR),
// without an intermediate nlohmann document: for a population of graphs the document's
// allocations, and copying and freeing it, cost several times more than the bytes. The bytes are
// those of `make_checkpoint(...).dump()` and of `to_cbor(make_checkpoint(...))`; tests compare
// them.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/cbor_writer.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/stage.hpp"
#include "core/version.hpp"

namespace gnp {

inline constexpr const char* checkpoint_format_name = "gnp-checkpoint";
inline constexpr const char* checkpoint_checksum_key = "content_sha256";
/// The value a checkpoint is encoded with before `seal_checkpoint` puts its checksum there.
inline const std::string& checkpoint_checksum_placeholder() {
  static const std::string zeros(64, '0');
  return zeros;
}

/// Computes the checksum of `bytes`, a checkpoint encoded in `format` ("json" or "cbor") with
/// the placeholder as its `content_sha256`, and writes it over the placeholder.
void seal_checkpoint(std::string& bytes, const std::string& format);

/// Throws corrupt_checkpoint when `bytes` (the file, in `format`), whose document is `doc`, does
/// not carry the checksum of its content. Checkpoints before format version 3 have none.
void check_checkpoint_seal(const std::string& bytes, const std::string& format,
                           const nlohmann::json& doc);

class corrupt_checkpoint : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct checkpoint_policy {
  int keep_last = 3;            ///< the newest ones always kept
  int keep_every = 0;           ///< also keep generations divisible by this; 0: none
  std::string format = "json";  ///< "json" or "cbor"
  int every = 1;                ///< write generations divisible by this (and the last one)
  /// While the previous write is in flight, skip a due generation (not a keep_every one, not
  /// the last) instead of waiting for it.
  bool coalesce = false;
  /// With coalesce: the least time between two written generations, unless the later one is
  /// kept by keep_every or is the last.
  double min_interval_s = 0.0;
};

/// `gen-000042.json`
std::string checkpoint_file_name(std::uint64_t generation, const std::string& format);

/// The generation in a file name `<prefix>NNNNNN.<ext>` (six digits or more, ext one of
/// `extensions`), or nothing when the name has another form.
std::optional<std::uint64_t> generation_of_file_name(const std::string& file,
                                                     const std::string& prefix,
                                                     std::initializer_list<const char*> extensions);

/// Checkpoint files in `dir` as (generation, path), oldest first; ignores other files.
std::vector<std::pair<std::uint64_t, std::filesystem::path>> list_checkpoints(
    const std::filesystem::path& dir);

/// Writes `bytes`, a checkpoint already encoded in `policy.format`, as generation `generation`
/// and applies the retention policy.
void write_checkpoint_file(const std::filesystem::path& dir, std::uint64_t generation,
                           const std::string& bytes, const checkpoint_policy& policy);

/// Writes several encoded checkpoints, (generation, bytes) in ascending generations, with one
/// durability barrier (`write_files_atomic`), then applies the retention policy once.
void write_checkpoint_files(const std::filesystem::path& dir,
                            const std::vector<std::pair<std::uint64_t, const std::string*>>& files,
                            const checkpoint_policy& policy);

/// Encodes `doc` in `policy.format` and writes it with `write_checkpoint_file`.
void write_checkpoint_document(const std::filesystem::path& dir, std::uint64_t generation,
                               const nlohmann::json& doc, const checkpoint_policy& policy);

/// Parses a checkpoint file and checks its format name, version and config hash (equal to
/// `expected_config_hash` or, when not empty, to `also_accepted`). Throws corrupt_checkpoint
/// (unreadable, truncated, malformed) or input_error (wrong format or version, config mismatch).
nlohmann::json read_checkpoint_document(const std::filesystem::path& file,
                                        const std::string& expected_config_hash,
                                        const std::string& also_accepted = {});

/// Cuts a run's stats.csv back to the `bytes` that the checkpoint of `generation` recorded (the
/// rows of later generations go) and checks that it ends with `last_row`. Throws input_error
/// naming the file when it is shorter or ends otherwise: the run directory was changed.
void cut_stats_csv(const std::filesystem::path& file, std::uint64_t bytes, std::uint64_t generation,
                   const std::string& last_row);

/// The checkpoint document of an engine state; `resume_stage` is the pipeline index to continue at.
template <Genome G>
nlohmann::json make_checkpoint(const engine_state<G>& s, std::size_t resume_stage,
                               const nlohmann::json& timing) {
  // Assigned member by member with moves: an initializer list would copy every subtree.
  nlohmann::json pop = nlohmann::json::array();
  pop.get_ref<nlohmann::json::array_t&>().reserve(s.pop.size());
  for (const auto& ind : s.pop)
    pop.push_back(ind);
  nlohmann::json doc = nlohmann::json::object();
  doc["format"] = checkpoint_format_name;
  doc["version"] = checkpoint_format_version;
  doc["config"] = s.config;
  doc["config_sha256"] = s.config_hash;
  doc[checkpoint_checksum_key] = checkpoint_checksum_placeholder();
  // Written only when a stage keeps tallies, so the checkpoints of other runs stay as they were.
  if (!s.counters.empty()) doc["counters"] = s.counters;
  doc["seed"] = s.seed;
  doc["generation"] = s.generation;
  doc["evaluations"] = s.evaluations;
  doc["next_id"] = s.next_id;
  doc["resume_stage"] = resume_stage;
  doc["population"] = std::move(pop);
  doc["best"] = s.best ? nlohmann::json(*s.best) : nlohmann::json();
  doc["last_stats"] = s.last_stats ? nlohmann::json(*s.last_stats) : nlohmann::json();
  doc["stats_csv_bytes"] = s.stats_csv_bytes;
  doc["problem_state"] = s.problem_state;
  doc["timing"] = timing;
  return doc;
}

/// Writes an individual as its document (core/individual.hpp) is written, in either format
/// (`json_writer` or `cbor_writer`), its genome through the genome's own writer when it has one.
template <class W, Genome G>
void write_individual(W& w, const individual<G>& ind) {
  // The document holds null for a non-finite number.
  auto number_or_null = [&](double x) {
    if (std::isfinite(x))
      w.number(x);
    else
      w.null();
  };
  w.begin_object(8);
  w.key("birth_generation");
  w.number(ind.birth_generation);
  w.key("evaluated");
  w.boolean(ind.evaluated);
  w.key("evaluations");
  w.number(ind.evaluations);
  w.key("fitness");
  number_or_null(ind.fitness);
  w.key("genome");
  write_value(w, ind.genome);
  w.key("id");
  w.number(ind.id);
  w.key("objectives");
  w.begin_array(ind.objectives.size());
  for (const double o : ind.objectives)
    number_or_null(o);
  w.end_array();
  w.key("parents");
  w.begin_array(ind.parents.size());
  for (const std::uint64_t p : ind.parents)
    w.number(p);
  w.end_array();
  w.end_object();
}

template <Genome G>
void write_json(json_writer& w, const individual<G>& ind) {
  write_individual(w, ind);
}
template <Genome G>
void write_cbor(cbor_writer& w, const individual<G>& ind) {
  write_individual(w, ind);
}

/// The encoded parts of a checkpoint that stay the same through a run (the config and the
/// problem's state, which for trained nodes is megabytes of tables), in the checkpoint's format:
/// a writer that keeps them copies them instead of encoding them again for every checkpoint.
struct checkpoint_constants {
  std::string config;
  std::string problem_state;
};

/// The constants of `s` encoded as `format` ("json" or "cbor") encodes them.
template <Genome G>
checkpoint_constants encode_checkpoint_constants(const engine_state<G>& s,
                                                 const std::string& format) {
  checkpoint_constants c;
  if (format == "cbor") {
    cbor_writer(c.config).document(s.config);
    cbor_writer(c.problem_state).document(s.problem_state);
  } else {
    c.config = s.config.dump();
    c.problem_state = s.problem_state.dump();
  }
  return c;
}

/// Writes `make_checkpoint(s, resume_stage, timing)` through `w` (a `json_writer` or a
/// `cbor_writer`) without building it, the keys in sorted order. With `constants` (those of
/// `s`, in w's format), their bytes are copied instead of encoded.
template <class W, Genome G>
void write_checkpoint(W& w, const engine_state<G>& s, std::size_t resume_stage,
                      const nlohmann::json& timing,
                      const checkpoint_constants* constants = nullptr) {
  w.begin_object(s.counters.empty() ? 16 : 17);
  w.key("best");
  if (s.best)
    write_individual(w, *s.best);
  else
    w.null();
  w.key("config");
  if (constants != nullptr)
    w.raw(constants->config);
  else
    w.document(s.config);
  w.key("config_sha256");
  w.string(s.config_hash);
  w.key(checkpoint_checksum_key);
  w.string(checkpoint_checksum_placeholder());
  if (!s.counters.empty()) {
    w.key("counters");
    w.begin_object(s.counters.size());
    for (const auto& [name, count] : s.counters) {
      w.key(name);
      w.number(count);
    }
    w.end_object();
  }
  w.key("evaluations");
  w.number(s.evaluations);
  w.key("format");
  w.string(checkpoint_format_name);
  w.key("generation");
  w.number(s.generation);
  w.key("last_stats");
  if (s.last_stats)
    write_value(w, *s.last_stats);
  else
    w.null();
  w.key("next_id");
  w.number(s.next_id);
  w.key("population");
  w.begin_array(s.pop.size());
  for (const auto& ind : s.pop)
    write_individual(w, ind);
  w.end_array();
  w.key("problem_state");
  if (constants != nullptr)
    w.raw(constants->problem_state);
  else
    w.document(s.problem_state);
  w.key("resume_stage");
  w.number(resume_stage);
  w.key("seed");
  w.number(s.seed);
  w.key("stats_csv_bytes");
  w.number(s.stats_csv_bytes);
  w.key("timing");
  w.document(timing);
  w.key("version");
  w.number(checkpoint_format_version);
  w.end_object();
}

/// Appends `make_checkpoint(s, resume_stage, timing).dump()` to `out` (see write_checkpoint).
template <Genome G>
void append_checkpoint_text(std::string& out, const engine_state<G>& s, std::size_t resume_stage,
                            const nlohmann::json& timing,
                            const checkpoint_constants* constants = nullptr) {
  json_writer w(out);
  write_checkpoint(w, s, resume_stage, timing, constants);
}

/// Replaces `out` with the checkpoint file's bytes in `format`: "json", the text of
/// `append_checkpoint_text` and a newline, or "cbor", the bytes of `to_cbor(make_checkpoint(...))`
/// (both written without a document). `out` keeps its capacity, so a caller that reuses one
/// buffer does not allocate and fault in megabytes of fresh memory every generation.
template <Genome G>
void encode_checkpoint(std::string& out, const engine_state<G>& s, std::size_t resume_stage,
                       const nlohmann::json& timing, const std::string& format,
                       const checkpoint_constants* constants = nullptr) {
  out.clear();
  if (format == "cbor") {
    cbor_writer w(out);
    write_checkpoint(w, s, resume_stage, timing, constants);
  } else {
    append_checkpoint_text(out, s, resume_stage, timing, constants);
    out += '\n';
  }
  seal_checkpoint(out, format);
}

/// Checks a genome read from a checkpoint against the run's space, for a space that can tell
/// (`validate`): a GNP graph naming a node function its library lacks decodes, and would only
/// fail when it is evaluated, as a runtime error in the middle of the resumed run.
template <Genome G>
void check_restored_genome(const engine_state<G>& s, const G& g) {
  if constexpr (requires(const typename G::space_type& space) { space.validate(g); }) {
    if (s.space == nullptr) return;
    try {
      s.space->validate(g);
    } catch (const input_error& e) {
      throw e.nested("genome");
    }
  }
}

/// Restores the evolving part of an engine state; returns the resume stage index. A version 1
/// checkpoint holds the whole statistics history instead of the length of stats.csv: the file
/// it implies goes to `version1_stats_csv` (unless null), which is left empty for version 2.
/// Throws corrupt_checkpoint when a field is missing or malformed, or a genome does not fit the
/// run's space.
template <Genome G>
std::size_t restore_checkpoint(const nlohmann::json& doc, engine_state<G>& s,
                               std::string* version1_stats_csv = nullptr) {
  const char* field = "generation";
  try {
    s.generation = doc.at("generation").get<std::uint64_t>();
    field = "evaluations";
    s.evaluations = doc.at("evaluations").get<std::uint64_t>();
    field = "next_id";
    s.next_id = doc.at("next_id").get<std::uint64_t>();
    field = "population";
    s.pop.clear();
    const nlohmann::json& pop = doc.at("population");
    s.pop.reserve(pop.size());
    for (std::size_t i = 0; i < pop.size(); ++i) {
      try {
        s.pop.push_back(pop.at(i).get<individual<G>>());
        check_restored_genome(s, s.pop.back().genome);
      } catch (const input_error& e) {
        // Which individual, not only which of its fields.
        throw corrupt_checkpoint(e.nested(join_path("population", i)).what());
      }
    }
    if (s.pop.size() != s.population_size)
      throw corrupt_checkpoint("population: holds " + std::to_string(s.pop.size()) +
                               " individuals, the config says " +
                               std::to_string(s.population_size));
    field = "best";
    s.best.reset();
    if (!doc.at("best").is_null()) {
      s.best = doc.at("best").get<individual<G>>();
      check_restored_genome(s, s.best->genome);
    }
    s.last_stats.reset();
    if (doc.contains("history")) {
      field = "history";
      const auto history = doc.at("history").get<std::vector<generation_stats>>();
      std::string csv = stats_csv_header();
      for (const auto& h : history)
        csv += stats_csv_row(h);
      if (!history.empty()) s.last_stats = history.back();
      s.stats_csv_bytes = csv.size();
      if (version1_stats_csv) *version1_stats_csv = std::move(csv);
    } else {
      field = "last_stats";
      if (!doc.at("last_stats").is_null())
        s.last_stats = doc.at("last_stats").get<generation_stats>();
      field = "stats_csv_bytes";
      s.stats_csv_bytes = doc.at("stats_csv_bytes").get<std::uint64_t>();
    }
    field = "counters";
    s.counters.clear();
    if (doc.contains("counters"))
      s.counters = doc.at("counters").get<std::map<std::string, std::uint64_t>>();
    field = "problem_state";
    s.problem_state = doc.at("problem_state");
    field = "resume_stage";
    const auto resume_stage = doc.at("resume_stage").get<std::size_t>();
    if (s.config.contains("pipeline") && resume_stage >= s.config.at("pipeline").size())
      throw corrupt_checkpoint("resume_stage: " + std::to_string(resume_stage) +
                               " is past the pipeline's " +
                               std::to_string(s.config.at("pipeline").size()) + " stages");
    return resume_stage;
  } catch (const corrupt_checkpoint&) {
    throw;
  } catch (const std::exception& e) {
    throw corrupt_checkpoint(std::string(field) + ": " + e.what());
  }
}

}  // namespace gnp
