#include "model/model_rules.hpp"

#include "geometry/errors.hpp"
#include "geometry/segment.hpp"
#include "geometry/text_io.hpp"

#include <algorithm>

namespace ascat {

namespace {
// Coordinates in messages come from user input (a certificate) and may have
// thousands of digits: they are cut to a readable length.
std::string shown(const Point& p) { return excerpt(format_point(p), 60); }
}  // namespace

Illegal check_frame(const Model& m, const Frame& f) {
  if (f.z.is_zero()) return std::string("frame with z = 0 (a frame must be a similarity)");
  if (m.dimension == 1 && !f.z.is_real()) {
    return "frame z = " + shown(f.z) + " is not real, but the model is the line";
  }
  return std::nullopt;
}

namespace {
Illegal check_robot(const Configuration& c, int k) {
  if (k < 0 || static_cast<std::size_t>(k) >= c.size()) {
    return "robot " + std::to_string(k) + " does not exist (" + std::to_string(c.size()) + " robots)";
  }
  return std::nullopt;
}
}  // namespace

Illegal check_look_compute(const Configuration& c, const Model& m, const LookCompute& s) {
  if (auto e = check_robot(c, s.robot)) return e;
  const Robot& r = c[static_cast<std::size_t>(s.robot)];
  if (!r.idle()) {
    return "robot " + std::to_string(s.robot) + " computes while moving (l = " + shown(r.l) +
           ", d = " + shown(r.d) + ")";
  }
  return check_frame(m, s.frame);
}

Illegal check_move(const Configuration& c, const Model& m, const MoveStep& s) {
  if (auto e = check_robot(c, s.robot)) return e;
  const Robot& r = c[static_cast<std::size_t>(s.robot)];
  const std::string who = "robot " + std::to_string(s.robot);
  if (r.idle()) return who + " moves while idle (l = d = " + shown(r.l) + ")";
  if (!in_half_open_segment(s.to, r.l, r.d)) {
    return who + " stops at " + shown(s.to) + ", outside ]" + shown(r.l) + ", " +
           shown(r.d) + "]";
  }
  if (s.interrupt == Interrupt::yes && !m.flexible()) {
    return who + " is interrupted, but moves are rigid";
  }
  if (sgn(m.min_move) > 0 && s.to != r.d && dist2(r.l, s.to) < m.min_move * m.min_move) {
    return who + " moves less than min-move " + excerpt(format_rational(m.min_move)) +
           " without reaching its destination";
  }
  return std::nullopt;
}

Robot after_look_compute(const Robot& r, const LookCompute& s, const Point& local_destination) {
  return {r.l, to_global(s.frame, r.l, local_destination)};
}

Robot after_move(const Robot& r, const MoveStep& s) {
  return {s.to, s.interrupt == Interrupt::yes ? s.to : r.d};
}

void apply_look_compute(Configuration& c, const LookCompute& s, const Point& local_destination) {
  Robot& r = c[static_cast<std::size_t>(s.robot)];
  r = after_look_compute(r, s, local_destination);
}

void apply_move(Configuration& c, const MoveStep& s) {
  Robot& r = c[static_cast<std::size_t>(s.robot)];
  r = after_move(r, s);
}

Illegal check_configuration(const Configuration& c, const Model& m) {
  if (c.empty()) return std::string("a configuration needs at least one robot");
  if (m.dimension == 1 && !on_the_line(c)) {
    return std::string("configuration has a point off the real axis, but the model is the line");
  }
  return std::nullopt;
}

Illegal check_destination(const Model& m, const Point& local_destination) {
  if (m.dimension == 1 && !local_destination.is_real()) {
    return "destination " + shown(local_destination) + " is not on the line";
  }
  return std::nullopt;
}

}  // namespace ascat
