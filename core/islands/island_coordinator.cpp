#include "core/islands/island_coordinator.hpp"

#include <cmath>

#include "core/individual.hpp"
#include "core/islands/manifest.hpp"

namespace gnp {

island_coordinator::island_coordinator(island_link& link, std::filesystem::path run_dir,
                                       std::string config_hash, std::string checkpoint_format)
    : m_link(link),
      m_run(std::move(run_dir)),
      m_hash(std::move(config_hash)),
      m_format(std::move(checkpoint_format)) {}

stop_vote combine_votes(const std::vector<stop_vote>& votes) {
  stop_vote out = votes.at(0);
  out.evaluations = 0;
  for (const auto& v : votes) {
    if (v.generation != out.generation)
      throw island_failure("islands out of step: generation " + std::to_string(v.generation) +
                           " meets generation " + std::to_string(out.generation));
    out.evaluations += v.evaluations;
    if (fitter(v.best, out.best)) out.best = v.best;
    out.elapsed_seconds = std::max(out.elapsed_seconds, v.elapsed_seconds);
    if (out.signal == 0) out.signal = v.signal;
  }
  return out;
}

std::vector<stop_vote> island_coordinator::exchange(const stop_vote& mine,
                                                    nlohmann::json* records) {
  const nlohmann::json payload = {
      {"generation", mine.generation},
      {"evaluations", mine.evaluations},
      {"best", std::isnan(mine.best) ? nlohmann::json() : nlohmann::json(mine.best)},
      {"elapsed", mine.elapsed_seconds},
      {"signal", mine.signal},
      {"migration", m_link.migration_record}};
  const auto bytes = nlohmann::json::to_cbor(payload);
  const auto all = m_link.all_gather(std::string(bytes.begin(), bytes.end()));
  std::vector<stop_vote> votes;
  if (records) *records = nlohmann::json::array();
  for (const auto& b : all) {
    const auto j = nlohmann::json::from_cbor(b.begin(), b.end());
    stop_vote v;
    v.generation = j.at("generation").get<std::uint64_t>();
    v.evaluations = j.at("evaluations").get<std::uint64_t>();
    if (!j.at("best").is_null()) v.best = j.at("best").get<double>();
    v.elapsed_seconds = j.at("elapsed").get<double>();
    v.signal = j.at("signal").get<int>();
    votes.push_back(v);
    if (records) records->push_back(j.at("migration"));
  }
  return votes;
}

void island_coordinator::write_pending_manifest() {
  if (!m_pending) return;
  if (m_link.index() == 0) {
    // The manifest a resume started from stays as it is (it holds the migrations of its
    // generation, which the resumed run did not redo); one a resume passed over because it was
    // changed after it was written is replaced by what the run computed.
    const auto file = m_run / "checkpoints" / manifest_file_name(*m_pending);
    if (!std::filesystem::exists(file) || !manifest_is_sealed(file))
      write_manifest(m_run, *m_pending, m_link.count(), m_hash, m_format, m_pending_records);
  }
  // No island starts the next checkpoint (whose retention may remove the files an older
  // manifest names) before the new manifest is in place.
  m_link.all_gather({});
}

stop_vote island_coordinator::coordinate(const stop_vote& mine) {
  nlohmann::json records;
  const stop_vote decision = combine_votes(exchange(mine, &records));
  write_pending_manifest();
  m_pending = mine.generation;
  m_pending_records = std::move(records);
  return decision;
}

stop_vote island_coordinator::finish(const stop_vote& mine) {
  const stop_vote total = combine_votes(exchange(mine, nullptr));
  write_pending_manifest();
  m_pending.reset();
  if (m_link.index() == 0) merge_island_results(m_run, m_link.count());
  return total;
}

}  // namespace gnp
