#pragma once
// A compiled fuzzy system whose inputs are bound to the robot's sensors (sensor_input.hpp), the
// building block of the fuzzy logic controllers.
//
//   bound_system pursuit(load_fuzzy_system("configs/fuzzy/flc-pursuit.fll"), "flc-pursuit.fll");
//   const std::size_t steer = pursuit.output_index("steering");
//   const double* out = pursuit.evaluate(obs);   // out[steer] in the system's unit
//
// The compiled engine is immutable and shared between copies; each copy has its own inference
// state, so copies may run on different threads. `evaluate` allocates nothing.

#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "control/sensor_input.hpp"
#include "fuzzy/compiled_engine.hpp"
#include "fuzzy/system.hpp"
#include "sim/observation.hpp"

namespace gnp::control {

class bound_system {
 public:
  /// At most this many inputs and outputs.
  static constexpr std::size_t max_variables = 8;

  /// Compiles `s` and binds its inputs by name. Throws `gnp::input_error` at `where` (the file)
  /// for an input that is not a sensor, too many variables, or an invalid system.
  bound_system(const fuzzy::system& s, const std::string& where);

  /// The index of output `name`; throws `gnp::input_error` at `where` when there is none.
  std::size_t output_index(std::string_view name) const;
  std::size_t output_count() const noexcept { return m_engine->output_count(); }
  /// The input values the last `evaluate` read (one per input of the system).
  std::span<const double> last_inputs() const noexcept { return {m_in.data(), m_input_count}; }
  const fuzzy::system& definition() const noexcept { return m_engine->definition(); }

  /// Infers every output from the sensors in `obs`; the values stay valid until the next call.
  /// An output on which no rule fires takes its default value (NaN unless the file sets one).
  const double* evaluate(const sim::observation& obs) noexcept {
    for (std::size_t i = 0; i < m_input_count; ++i)
      m_in[i] = read_sensor(m_sensors[i], obs);
    m_engine->process(m_state, m_in.data(), m_out.data());
    return m_out.data();
  }

 private:
  std::shared_ptr<const fuzzy::compiled_engine> m_engine;
  fuzzy::compiled_engine::state m_state;
  std::array<sensor, max_variables> m_sensors{};
  std::size_t m_input_count = 0;
  std::array<double, max_variables> m_in{};
  std::array<double, max_variables> m_out{};
  std::string m_where;
};

}  // namespace gnp::control
