#include "record.hpp"

#include <vector>

#include "cli.hpp"

namespace tsf {

tsk_robot robot_from_wire(const trishake::RobotDescription &w) {
  tsk_robot r{};
  r.base_side_m = w.base_side_m();
  r.platform_side_m = w.platform_side_m();
  r.link_length_m = w.link_length_m();
  r.link_com_m = w.link_com_m();
  r.slider_mass_kg = w.slider_mass_kg();
  r.link_mass_kg = w.link_mass_kg();
  r.link_inertia_kgm2 = w.link_inertia_kgm2();
  r.platform_mass_kg = w.platform_mass_kg();
  r.platform_inertia_kgm2 = w.platform_inertia_kgm2();
  r.gravity_mps2[0] = w.gravity_mps2()[0];
  r.gravity_mps2[1] = w.gravity_mps2()[1];
  r.slider_damping_Nspm = w.slider_damping_Nspm();
  r.limits.stroke_half_m = w.limits().stroke_half_m();
  r.limits.force_peak_N = w.limits().force_peak_N();
  r.limits.speed_max_mps = w.limits().speed_max_mps();
  r.limits.cos_phi_a_min = w.limits().cos_phi_a_min();
  r.limits.cond_h_max = w.limits().cond_h_max();
  return r;
}

trishake::MotionRecord wire_record(const tsr_record &disp) {
  trishake::MotionRecord m;
  m.dt_s(disp.dt_s);
  // Channels by TSK_AXIS_*; an absent one stays an empty sequence ("no
  // record on this axis").
  auto channel = [&disp](int axis) {
    const double *c = disp.chan[axis];
    return c ? std::vector<double>(c, c + disp.n) : std::vector<double>();
  };
  m.theta_rad(channel(TSK_AXIS_THETA));
  m.x_m(channel(TSK_AXIS_X));
  m.y_m(channel(TSK_AXIS_Y));
  return m;
}

bool record_fits_daemon(const trishake::ServerInfo &info, size_t n, std::string *why) {
  if (info.max_record_samples() == 0) {
    *why = "the daemon does not play records (its ServerInfo.max_record_samples is 0)";
    return false;
  }
  if (n > info.max_record_samples()) {
    *why = format("%zu record samples, the daemon plays at most %u", n,
                  static_cast<unsigned>(info.max_record_samples()));
    return false;
  }
  return true;
}

} // namespace tsf
