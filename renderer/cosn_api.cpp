// include/specula/cosn.h over the internal method library (shading/cosn/cosn.h) of the chosen
// lane set (dispatch/lane_choice.h): the methods' entries are that set's code. Every public
// function catches at the boundary: no exception leaves it (an allocation failure becomes an
// error value).
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "dispatch/lane_choice.h"
#include "shading/cosn/cosn.h"
#include "shading/cosn/method_support.h"
#include "specula/cosn.h"

namespace specula::cosn {

struct PreparedMethod::State {
  Prepared prepared;
};

namespace {
std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

std::span<const Method* const> methods_of_chosen_lanes() {
  const Result<const LaneSet*>& lanes = chosen_lane_set();
  return lanes ? (*lanes)->all_methods() : std::span<const Method* const>{};
}

std::string known_methods() {
  std::string known;
  for (const Method* m : methods_of_chosen_lanes()) known += (known.empty() ? "" : ", ") + std::string(m->name);
  return known;
}
}  // namespace

std::string_view to_string(BoundKind kind) {
  return kind == BoundKind::certified ? "certified" : "estimated";
}

double reference(double x, double n) {
  if (!(x > 0.0)) return 0.0;  // x <= 0 or NaN
  if (x >= 1.0) return 1.0;
  return std::pow(x, detail::clamp_exponent(n));
}

std::vector<MethodInfo> list_methods() {
  try {
    std::vector<MethodInfo> out;
    for (const Method* m : methods_of_chosen_lanes()) out.push_back(*m);
    return out;
  } catch (...) {
    return {};  // only an allocation failure: no method can be listed
  }
}

const MethodInfo& PreparedMethod::method() const { return *state_->prepared.method; }
double PreparedMethod::exponent() const { return state_->prepared.n; }
double PreparedMethod::bound() const { return state_->prepared.bound; }
BoundKind PreparedMethod::bound_kind() const { return state_->prepared.bound_kind(); }

Result<PreparedMethod> prepare(std::string_view method_name, double n) {
  try {
    const Result<const LaneSet*>& lanes = chosen_lane_set();
    if (!lanes) return Error{lanes.error()};
    const Method* m = (*lanes)->find_method(method_name);
    if (!m)
      return Error{"cos^n method '" + std::string(method_name) + "' is unknown (known: " +
                   known_methods() + ")"};
    if (!(n >= 0.0 && n <= 10000.0))  // also NaN
      return Error{"cos^n exponent " + number(n) + " is outside [0, 10000]"};
    return PreparedMethod(std::make_shared<const PreparedMethod::State>(
        PreparedMethod::State{m->prepare(n)}));
  } catch (const std::exception& e) {
    return Error{std::string("cos^n prepare: ") + e.what()};
  } catch (...) {
    return Error{"cos^n prepare: unknown failure"};
  }
}

Status eval(const PreparedMethod& prepared, std::span<const float> x, std::span<float> y) {
  try {
    if (x.size() != y.size())
      return Error{"cos^n eval: " + std::to_string(x.size()) + " inputs but " +
                   std::to_string(y.size()) + " outputs (the sizes must be equal)"};
    const Prepared& p = prepared.state_->prepared;
    p.method->eval_span(p, x.data(), y.data(), x.size());
    return {};
  } catch (const std::exception& e) {
    return Error{std::string("cos^n eval: ") + e.what()};
  } catch (...) {
    return Error{"cos^n eval: unknown failure"};
  }
}

}  // namespace specula::cosn
