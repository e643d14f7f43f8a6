#include <algorithm>

#include "engine/simulation/builtin_simulation.h"
#include "engine/io/series_csv.h"
#include "engine/summary/run_summary.h"

namespace seaprop {

Result<std::string> BuiltinSimulation::summary_json() const {
  if (!finished()) return Status::failed_precondition("summary: the run has not finished");
  SummaryInputs inputs{model_.get(), &series_, &events_, propeller_->name(), propeller_->notes()};
  return run_summary_json(inputs);
}

std::string BuiltinSimulation::force_field_csv() const {
  // The pose of the last solved step (the surge offset is already the next one's).
  const double t_last = std::max<std::int64_t>(step_ - 1, 0) * model_->time_step_s;
  RigidBodyState pose = motions_ ? motions_->pose(motion_state(t_last), surge_offset_m_) : RigidBodyState::identity();
  if (!motions_) pose.origin_m = Eigen::Vector3d(surge_offset_m_, 0, 0);
  std::string text = "x_m,y_m,z_m,volume_m3,axial_x_N,axial_y_N,axial_z_N,tangential_x_N,tangential_y_N,tangential_z_N\n";
  for (const auto& cell : propeller_->force_field(pose)) {
    const double values[] = {cell.centre_m.x(), cell.centre_m.y(), cell.centre_m.z(), cell.volume_m3,
                             cell.axial_n.x(),  cell.axial_n.y(),  cell.axial_n.z(),  cell.tangential_n.x(),
                             cell.tangential_n.y(), cell.tangential_n.z()};
    for (std::size_t i = 0; i < std::size(values); ++i) {
      if (i > 0) text += ',';
      append_double(text, values[i]);
    }
    text += '\n';
  }
  return text;
}

}  // namespace seaprop
