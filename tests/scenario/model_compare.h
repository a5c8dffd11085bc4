#pragma once
// Two Models compared field by field (everything a deck says; where a value came from and the
// file's name apart): the differences, one a line, each named by its place in the Model.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "hsri3d/model/model.h"

namespace hsri3d::test {

class ModelDiff {
 public:
  // tolerance: relative (0 = bit-identical)
  explicit ModelDiff(double tolerance = 0.0) : tol_(tolerance) {}

  void num(const std::string& what, double a, double b) {
    const bool same = tol_ == 0.0 ? (a == b || (std::isnan(a) && std::isnan(b)))
                                  : std::fabs(a - b) <= tol_ * std::max(1.0, std::fabs(a));
    if (!same) {
      std::ostringstream s;
      s.precision(17);
      s << what << ": " << a << " != " << b;
      out_.push_back(s.str());
    }
  }
  void vec(const std::string& what, const Vec3& a, const Vec3& b) {
    for (int i = 0; i < 3; ++i) num(what + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
  void text(const std::string& what, const std::string& a, const std::string& b) {
    if (a != b) out_.push_back(what + ": \"" + a + "\" != \"" + b + "\"");
  }
  void law(const std::string& w, const LoadDeflectionLaw& a, const LoadDeflectionLaw& b) {
    num(w + ".k1", a.k1, b.k1);
    num(w + ".k2", a.k2, b.k2);
    num(w + ".k3", a.k3, b.k3);
    num(w + ".damping", a.damping, b.damping);
    num(w + ".fmax", a.fmax, b.fmax);
    num(w + ".unloading_slope", a.unloading_slope, b.unloading_slope);
    num(w + ".damping_full_on", a.damping_full_on, b.damping_full_on);
  }
  void initial(const std::string& w, const InitialConditions& a, const InitialConditions& b) {
    vec(w + ".torso_position", a.torso_position, b.torso_position);
    vec(w + ".torso_velocity", a.torso_velocity, b.torso_velocity);
    for (int s = 0; s < kSegments; ++s) {
      vec(w + ".angles" + std::to_string(s), a.angles[s], b.angles[s]);
      vec(w + ".rates" + std::to_string(s), a.rates[s], b.rates[s]);
    }
    vec(w + ".vehicle_position", a.vehicle_position, b.vehicle_position);
    vec(w + ".vehicle_velocity", a.vehicle_velocity, b.vehicle_velocity);
    vec(w + ".vehicle_angles", a.vehicle_angles, b.vehicle_angles);
    vec(w + ".vehicle_rates", a.vehicle_rates, b.vehicle_rates);
  }

  void model(const Model& a, const Model& b) {
    text("title", a.title, b.title);
    num("deck_number", a.deck_number, b.deck_number);
    for (int s = 0; s < kSegments; ++s) {
      const std::string w = std::string("segments.") + segment_name(static_cast<Segment>(s));
      num(w + ".mass", a.segments[s].mass, b.segments[s].mass);
      vec(w + ".inertia", a.segments[s].inertia, b.segments[s].inertia);
      num(w + ".from_dimensions", a.segments[s].inertia_from_dimensions,
          b.segments[s].inertia_from_dimensions);
      vec(w + ".dimensions", a.segments[s].dimensions, b.segments[s].dimensions);
      num(w + ".lower_joint", a.segments[s].lower_joint, b.segments[s].lower_joint);
      num(w + ".upper_joint", a.segments[s].upper_joint, b.segments[s].upper_joint);
    }
    for (int e = 0; e < kMaxEllipsoids; ++e) {
      const auto &x = a.ellipsoids[e], &y = b.ellipsoids[e];
      const std::string w = "ellipsoid " + std::to_string(e + 1);
      num(w + ".present", x.present, y.present);
      if (!x.present || !y.present) continue;
      num(w + ".number", x.number, y.number);
      text(w + ".name", x.name, y.name);
      num(w + ".segment", static_cast<int>(x.segment), static_cast<int>(y.segment));
      vec(w + ".center", x.center_b, y.center_b);
      vec(w + ".semiaxes", x.semiaxes, y.semiaxes);
    }
    for (int k = 0; k < kMaxContacts; ++k) {
      const auto &x = a.contacts[k], &y = b.contacts[k];
      const std::string w = "contact " + std::to_string(k + 1);
      num(w + ".present", x.present, y.present);
      if (!x.present || !y.present) continue;
      num(w + ".number", x.number, y.number);
      text(w + ".name", x.name, y.name);
      num(w + ".origin_in_front", x.origin_in_front, y.origin_in_front);
      law(w + ".law", x.law, y.law);
      num(w + ".penetration_limit", x.penetration_limit, y.penetration_limit);
      num(w + ".edge_constant", x.edge_constant, y.edge_constant);
      num(w + ".keyframes", static_cast<double>(x.keyframes.size()),
          static_cast<double>(y.keyframes.size()));
      for (std::size_t i = 0; i < std::min(x.keyframes.size(), y.keyframes.size()); ++i) {
        num(w + ".time" + std::to_string(i), x.keyframes[i].time, y.keyframes[i].time);
        for (int c = 0; c < 3; ++c)
          vec(w + ".corner" + std::to_string(i) + "." + std::to_string(c),
              x.keyframes[i].corners_v[c], y.keyframes[i].corners_v[c]);
      }
    }
    for (int n = 0; n < kBeltSegments; ++n) {
      const auto &x = a.belts[n], &y = b.belts[n];
      const std::string w = std::string("belt ") + belt_name(n);
      num(w + ".defined", x.defined, y.defined);
      num(w + ".used", x.used, y.used);
      vec(w + ".anchor", x.anchor_v, y.anchor_v);
      vec(w + ".attachment", x.attachment_b, y.attachment_b);
      law(w + ".law", x.law, y.law);
      num(w + ".slack", x.slack, y.slack);
      num(w + ".tolerance", x.tolerance, y.tolerance);
    }
    for (int j = 0; j < 2; ++j) {
      const auto &x = a.joints[j], &y = b.joints[j];
      const std::string w = joint_name(j);
      vec(w + ".elastic", x.elastic, y.elastic);
      num(w + ".yaw_stop_k", x.yaw_stop_k, y.yaw_stop_k);
      num(w + ".yaw_stop_angle", x.yaw_stop_angle, y.yaw_stop_angle);
      num(w + ".roll_stop_k", x.roll_stop_k, y.roll_stop_k);
      num(w + ".roll_stop_angle", x.roll_stop_angle, y.roll_stop_angle);
      num(w + ".pitch_upper_stop_k", x.pitch_upper_stop_k, y.pitch_upper_stop_k);
      num(w + ".pitch_upper_angle", x.pitch_upper_angle, y.pitch_upper_angle);
      num(w + ".pitch_lower_stop_k", x.pitch_lower_stop_k, y.pitch_lower_stop_k);
      num(w + ".pitch_lower_angle", x.pitch_lower_angle, y.pitch_lower_angle);
      vec(w + ".damping", x.damping, y.damping);
    }
    initial("initial_given", a.initial_given, b.initial_given);
    initial("initial", a.initial, b.initial);
    for (int t = 0; t < 6; ++t) {
      const auto &x = a.acceleration_tables[t].points, &y = b.acceleration_tables[t].points;
      const std::string w = "table " + std::to_string(t + 1);
      num(w + ".size", static_cast<double>(x.size()), static_cast<double>(y.size()));
      for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
        num(w + ".time" + std::to_string(i), x[i].first, y[i].first);
        num(w + ".value" + std::to_string(i), x[i].second, y[i].second);
      }
      num("profile_modifier" + std::to_string(t), a.profile_modifiers[t], b.profile_modifiers[t]);
    }
    num("debug_words", static_cast<double>(a.debug_words.size()),
        static_cast<double>(b.debug_words.size()));
    for (std::size_t i = 0; i < std::min(a.debug_words.size(), b.debug_words.size()); ++i) {
      num("debug.time" + std::to_string(i), a.debug_words[i].time, b.debug_words[i].time);
      num("debug.word" + std::to_string(i), a.debug_words[i].word, b.debug_words[i].word);
    }
    const auto &c = a.controls, &d = b.controls;
    num("dt_max", c.dt_max, d.dt_max);
    num("dt_print", c.dt_print, d.dt_print);
    num("starter", c.starter, d.starter);
    num("predictor_corrector", c.predictor_corrector, d.predictor_corrector);
    num("accel_min_magnitude", c.accel_min_magnitude, d.accel_min_magnitude);
    num("recording", c.recording, d.recording);
    num("velocity_change_limit", c.velocity_change_limit, d.velocity_change_limit);
    num("extrapolation_change_limit", c.extrapolation_change_limit, d.extrapolation_change_limit);
    num("velocity_convergence", c.velocity_convergence, d.velocity_convergence);
    num("time_epsilon", c.time_epsilon, d.time_epsilon);
    num("max_subdivisions", c.max_subdivisions, d.max_subdivisions);
    num("execution_time_limit_min", c.execution_time_limit_min, d.execution_time_limit_min);
    for (int i = 0; i < 12; ++i) num("weight" + std::to_string(i), c.weights[i], d.weights[i]);
    const auto &s = a.switches, &t = b.switches;
    num("t_max", s.t_max, t.t_max);
    num("gravity", s.gravity, t.gravity);
    num("list_input", s.list_input, t.list_input);
    num("summary_inhibition", s.summary_inhibition, t.summary_inhibition);
    num("initial_relative", s.initial_relative, t.initial_relative);
    num("energy", s.energy, t.energy);
    const auto &k = a.designations, &l = b.designations;
    num("seat_back", k.seat_back, l.seat_back);
    num("seat_cushion", k.seat_cushion, l.seat_cushion);
    num("chest", k.chest, l.chest);
    num("knee", k.knee, l.knee);
    num("forward_contacts", static_cast<double>(k.forward_contacts.size()),
        static_cast<double>(l.forward_contacts.size()));
    for (std::size_t i = 0; i < std::min(k.forward_contacts.size(), l.forward_contacts.size()); ++i)
      num("forward" + std::to_string(i), k.forward_contacts[i], l.forward_contacts[i]);
    const auto &x = a.tolerances, &y = b.tolerances;
    num("severity_index", x.severity_index, y.severity_index);
    num("pitch_concussion", x.pitch_concussion, y.pitch_concussion);
    num("head_side_accel", x.head_side_accel, y.head_side_accel);
    num("chest_force", x.chest_force, y.chest_force);
    num("knee_force", x.knee_force, y.knee_force);
    num("chest_ap_accel", x.chest_ap_accel, y.chest_ap_accel);
    num("chest_si_accel", x.chest_si_accel, y.chest_si_accel);
    num("flexible_torso", x.flexible_torso, y.flexible_torso);
    num("angles_given", x.angles_given, y.angles_given);
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        num("angle_lower", x.angle_lower[j][i], y.angle_lower[j][i]);
        num("angle_upper", x.angle_upper[j][i], y.angle_upper[j][i]);
      }
    num("inhibitions", static_cast<double>(a.inhibitions.size()),
        static_cast<double>(b.inhibitions.size()));
    for (std::size_t i = 0; i < std::min(a.inhibitions.size(), b.inhibitions.size()); ++i) {
      num("inhibition.ellipsoid", a.inhibitions[i].ellipsoid, b.inhibitions[i].ellipsoid);
      num("inhibition.contact", a.inhibitions[i].contact, b.inhibitions[i].contact);
      num("inhibition.mode", a.inhibitions[i].mode, b.inhibitions[i].mode);
    }
    num("probabilities.given", a.probabilities.given, b.probabilities.given);
    for (int i = 0; i < 3; ++i) {
      num("probability", a.probabilities.p[i], b.probabilities.p[i]);
      text("event name", a.probabilities.names[i], b.probabilities.names[i]);
    }
  }

  const std::vector<std::string>& differences() const { return out_; }
  std::string text() const {
    std::string s;
    for (const auto& d : out_) s += d + "\n";
    return s;
  }

 private:
  double tol_;
  std::vector<std::string> out_;
};

}  // namespace hsri3d::test
