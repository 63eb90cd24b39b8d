#include "loop.hpp"

#include "core/constants.hpp"

namespace magsim {

LoopColumns DeclareLoopColumns(LogLayout& layout, bool sensor_columns, std::vector<std::string> mode_names,
                               LoopExtraColumns extra) {
  LoopColumns c;
  c.time = layout.Add("time_s");
  c.attitude = layout.Add("roll_deg", kRadToDeg);
  layout.Add("pitch_deg", kRadToDeg);
  layout.Add("yaw_deg", kRadToDeg);
  c.rate = layout.AddXyz("w", "_deg_s", kRadToDeg);
  c.T_c = layout.AddXyz("Tc", "_Nm");
  c.T_applied = layout.AddXyz("T", "_Nm");
  c.m_x = layout.Add("m_x_Am2");
  c.m_z = layout.Add("m_z_Am2");
  c.tau_wheel = layout.Add("tau_wheel_Nm");
  c.h_wheel = layout.Add("h_wheel_Nms");
  c.wheel = !extra.no_wheel;
  c.B_used = layout.AddXyz("Bmodel", "_nT", kNanoteslaPerTesla);
  c.B_true = layout.AddXyz("Btrue", "_nT", kNanoteslaPerTesla);
  c.sensors = sensor_columns;
  if (sensor_columns) {
    c.m_y = layout.Add("m_y_Am2");
    c.b_meas = layout.AddXyz("Bmeas", "_nT", kNanoteslaPerTesla);
    c.attitude_est = layout.Add("roll_est_deg", kRadToDeg);
    layout.Add("pitch_est_deg", kRadToDeg);
    layout.Add("yaw_est_deg", kRadToDeg);
    c.rods_on = layout.Add("rods_on");
  }
  c.sun = extra.sun;
  if (extra.sun) {  // the TRUE Sun seen from the satellite, in body axes, and the illuminated fraction
    c.sun_B = layout.AddXyz("sun", "_B");
    c.illuminated_fraction = layout.Add("illuminated_fraction");
  }
  c.estimation = extra.estimation;
  if (extra.estimation) {  // determination error δθ in B, its angle, the rate error, 3σ of δθ, NEES
    c.attitude_error = layout.AddXyz("att_err", "_deg", kRadToDeg);
    c.error_angle = layout.Add("att_err_deg", kRadToDeg);
    c.rate_error = layout.AddXyz("w_err", "_deg_s", kRadToDeg);
    c.sigma3 = layout.AddXyz("att_3sigma", "_deg", kRadToDeg);
    c.nees = layout.Add("nees");
  }
  c.disturbances = extra.disturbances;
  if (extra.disturbances) {
    c.T_sources = layout.numeric().size();
    for (const DisturbanceEntry& d : kDisturbances) layout.AddXyz("T_" + std::string(d.column), "_Nm");
  }
  c.q_IB = layout.Add("q_IB_w");  // scalar first, as core/quaternion.hpp's QuaternionWxyz
  layout.Add("q_IB_x");
  layout.Add("q_IB_y");
  layout.Add("q_IB_z");
  c.w_BO = layout.AddXyz("w_BO", "_deg_s", kRadToDeg);
  c.mode = !mode_names.empty();
  if (c.mode) {
    c.mode_index = layout.numeric().size();
    layout.SetText("mode", std::move(mode_names));
  }
  return c;
}

}  // namespace magsim
