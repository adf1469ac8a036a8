#pragma once
// The bounded real-valued vector genome: a second genome beside GNP that proves the framework
// is generic, calibrates fuzzy controllers, and tests the engine without the simulator.
//
// Space parameters (config `genome.params`): dimension, lower, upper (the same bounds for every
// coordinate). Operators: `sbx` and `blend` crossover, `gaussian` and `polynomial` mutation.
// Problems: `sphere`, `rastrigin`, `rosenbrock` (minimised; fitness is minus the value).

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/cbor_writer.hpp"
#include "core/genome.hpp"
#include "core/json_io.hpp"
#include "core/schema.hpp"

namespace gnp {

class real_vector_space;

struct real_vector {
  using space_type = real_vector_space;
  static constexpr const char* kind_name = "real-vector";

  std::vector<double> values;

  friend bool operator==(const real_vector&, const real_vector&) = default;
};

std::uint64_t genome_hash(const real_vector& g) noexcept;
void to_json(nlohmann::json& j, const real_vector& g);
/// The bytes of `nlohmann::json(g).dump()`, without the document (checkpoints).
void write_json(json_writer& w, const real_vector& g);
/// The bytes of `to_cbor(nlohmann::json(g))`, without the document (checkpoints).
void write_cbor(cbor_writer& w, const real_vector& g);
void from_json(const nlohmann::json& j, real_vector& g);

class real_vector_space {
 public:
  /// From resolved `genome.params`; throws input_error when lower >= upper.
  explicit real_vector_space(const nlohmann::json& params);
  real_vector_space(std::size_t dimension, double lower, double upper);

  static const schema& param_schema();

  real_vector random(rng& r) const;
  /// A genome from outside (a checkpoint) has the space's dimension; the operators and problems
  /// index two vectors alike. Throws input_error at `values`.
  void validate(const real_vector& g) const;
  std::size_t dimension() const noexcept { return m_dimension; }
  double lower() const noexcept { return m_lower; }
  double upper() const noexcept { return m_upper; }
  double clamp(double x) const noexcept {
    return x < m_lower ? m_lower : (x > m_upper ? m_upper : x);
  }

 private:
  std::size_t m_dimension;
  double m_lower, m_upper;
};

static_assert(Genome<real_vector>);

}  // namespace gnp
