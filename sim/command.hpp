#pragma once
// What a controller asks the robot to do during one control step.
//
// A command is either a pair of wheel speeds or a (speed, steering) pair. Steering is the heading
// change, in degrees, that the robot attempts during the control step (positive turns
// counter-clockwise, to the left). The simulator converts a command to wheel speeds with
// `to_wheel_speeds` and clamps them to the wheel speed limit; the controller never needs to know
// the limit, but it may read it from the episode context.

#include <cstdint>

namespace gnp::sim {

enum class command_mode : std::uint8_t {
  wheels,  ///< `left_mps` and `right_mps` are the wheel speeds
  steer,   ///< `speed_mps` and `steer_deg` are the forward speed and the steering angle
};

struct command {
  command_mode mode = command_mode::wheels;
  double left_mps = 0.0;   ///< wheels mode: left wheel speed, m/s, positive forwards
  double right_mps = 0.0;  ///< wheels mode: right wheel speed, m/s, positive forwards
  double speed_mps = 0.0;  ///< steer mode: forward speed of the robot centre, m/s (< 0 reverses)
  double steer_deg = 0.0;  ///< steer mode: heading change over the control step, degrees, CCW +

  /// Both wheels stopped.
  static constexpr command stop() noexcept { return {}; }
  static constexpr command wheels(double left_mps, double right_mps) noexcept {
    return {command_mode::wheels, left_mps, right_mps, 0.0, 0.0};
  }
  static constexpr command steer(double speed_mps, double steer_deg) noexcept {
    return {command_mode::steer, 0.0, 0.0, speed_mps, steer_deg};
  }

  friend bool operator==(const command&, const command&) = default;
};

/// Wheel speeds in m/s, positive forwards.
struct wheel_speeds {
  double left_mps = 0.0;
  double right_mps = 0.0;
  friend bool operator==(const wheel_speeds&, const wheel_speeds&) = default;
};

/// The wheel speeds a command asks for, clamped to [-limit, limit].
///
/// Wheels mode clamps each wheel on its own. Steer mode turns (speed, steering) into a forward
/// speed v and a turn rate w = steer / dt, then wheel speeds v -+ w * separation / 2. When that
/// exceeds the limit the turn has priority: the forward speed is reduced first, so that the
/// heading change is kept, and only a turn that alone exceeds the limit is reduced (to a spin in
/// place at the limit). Non-finite inputs count as 0.
///
/// `wheel_separation_m` > 0, `wheel_speed_limit_mps` > 0 and `dt_s` > 0 are preconditions.
wheel_speeds to_wheel_speeds(const command& c, double wheel_separation_m,
                             double wheel_speed_limit_mps, double dt_s) noexcept;

/// `to_wheel_speeds` with its constants computed once, for a loop that converts many commands.
/// `to_wheel_speeds` is this with the constants computed per call.
class wheel_converter {
 public:
  wheel_converter(double wheel_separation_m, double wheel_speed_limit_mps, double dt_s) noexcept;
  wheel_speeds operator()(const command& c) const noexcept;

 private:
  double m_limit_mps;
  double m_half_diff_per_deg;  ///< wheel speed half difference per degree of steering
};

}  // namespace gnp::sim
