#include "core/genomes/real_vector.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gnp {

std::uint64_t genome_hash(const real_vector& g) noexcept {
  word_hash h;
  h.add(g.values.size());
  for (const double v : g.values)
    h.add_double(v);
  return h.value();
}

void to_json(nlohmann::json& j, const real_vector& g) {
  j = {{"values", g.values}};
}

namespace {
template <class W>
void write_genome(W& w, const real_vector& g) {
  w.begin_object(1);
  w.key("values");
  w.begin_array(g.values.size());
  for (const double v : g.values)
    w.number(v);
  w.end_array();
  w.end_object();
}
}  // namespace

void write_json(json_writer& w, const real_vector& g) {
  write_genome(w, g);
}

void write_cbor(cbor_writer& w, const real_vector& g) {
  write_genome(w, g);
}

void from_json(const nlohmann::json& j, real_vector& g) {
  if (!j.is_object() || !j.contains("values") || !j.at("values").is_array())
    throw input_error("values", "a real-vector genome needs an array 'values'");
  g.values.clear();
  for (std::size_t i = 0; i < j.at("values").size(); ++i) {
    const auto& v = j.at("values")[i];
    if (!v.is_number()) throw input_error(join_path("values", i), "must be a number");
    g.values.push_back(v.get<double>());
  }
}

const schema& real_vector_space::param_schema() {
  static const schema s = [] {
    schema t;
    t.integer("dimension", 10, 1, 100000, "number of coordinates");
    t.number("lower", -5.12, std::nullopt, std::nullopt, "lower bound of every coordinate");
    t.number("upper", 5.12, std::nullopt, std::nullopt, "upper bound of every coordinate");
    return t;
  }();
  return s;
}

real_vector_space::real_vector_space(const nlohmann::json& params)
    : real_vector_space(params.at("dimension").get<std::size_t>(), params.at("lower").get<double>(),
                        params.at("upper").get<double>()) {}

real_vector_space::real_vector_space(std::size_t dimension, double lower, double upper)
    : m_dimension(dimension), m_lower(lower), m_upper(upper) {
  if (!(lower < upper))
    throw input_error("upper", "must be greater than lower (" + std::to_string(lower) + ")");
}

void real_vector_space::validate(const real_vector& g) const {
  if (g.values.size() != m_dimension)
    throw input_error("values", "holds " + std::to_string(g.values.size()) +
                                    " numbers, the space has dimension " +
                                    std::to_string(m_dimension));
}

real_vector real_vector_space::random(rng& r) const {
  real_vector g;
  g.values.resize(m_dimension);
  for (auto& v : g.values)
    v = r.uniform(m_lower, m_upper);
  return g;
}

}  // namespace gnp
