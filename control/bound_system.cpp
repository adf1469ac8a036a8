#include "control/bound_system.hpp"

#include "core/error.hpp"

namespace gnp::control {

bound_system::bound_system(const fuzzy::system& s, const std::string& where) : m_where(where) {
  if (s.inputs.size() > max_variables || s.outputs.size() > max_variables)
    throw input_error(where, "at most " + std::to_string(max_variables) +
                                 " input and output variables are supported");
  const std::vector<sensor> sensors = bind_inputs(s, where);
  try {
    m_engine = std::make_shared<const fuzzy::compiled_engine>(s);
  } catch (const input_error& e) {
    throw input_error(where, e.what());
  }
  m_state = m_engine->make_state();
  m_input_count = sensors.size();
  for (std::size_t i = 0; i < sensors.size(); ++i)
    m_sensors[i] = sensors[i];
}

std::size_t bound_system::output_index(std::string_view name) const {
  const auto i = definition().find_output(name);
  if (!i) throw input_error(m_where, "no OutputVariable '" + std::string(name) + "'");
  return *i;
}

}  // namespace gnp::control
