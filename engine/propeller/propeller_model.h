// The propeller-model interface: the actuator disk (thesis Section 3.1) and
// the blade-resolved propeller (Section 3.2) both turn the inflow and the
// propeller speed setting into thrust and torque at each time step.
//
// Models are created by name from the PropellerModelRegistry, so adding a
// model never edits the simulation.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/estimated_input.h"
#include "engine/common/fluid.h"
#include "engine/common/sample_sink.h"
#include "engine/common/state_codec.h"
#include "engine/common/status.h"
#include "engine/propeller/open_water_curve.h"
#include "engine/propeller/propeller_geometry.h"
#include "engine/propeller/propeller_inflow.h"
#include "engine/propeller/speed_governor.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {

struct PropellerLoads {
  double thrust_n = 0;
  double torque_nm = 0;
  double rps = 0;
  double advance_ratio = 0;
  double kt = 0;
  double kq = 0;
  double va_mps = 0;   // advance velocity after the model's correction
  double vad_mps = 0;  // raw sampled inflow (AD: volume-weighted mean, Eq. 44's V_AD)
  int iterations = 0;  // corrector iterations this step (AD)
};

// Force a propeller model applies to the water in one cell of its volume (reference frame), N.
struct CellForce {
  Eigen::Vector3d centre_m;
  double volume_m3 = 0;
  Eigen::Vector3d axial_n;       // along −axis (the water is pushed aft)
  Eigen::Vector3d tangential_n;  // swirl in the rotation direction
};

// What every model is built from.
struct PropellerModelContext {
  PropellerGeometry geometry;
  FluidProperties fluid;
  const OpenWaterCurve* open_water = nullptr;  // outlives the model
  const PropellerInflow* inflow = nullptr;     // outlives the model
  v1::PropulsionModel parameters;              // the case's model section
  double time_step_s = 0;                      // the run's step (lag filters)
  double expanded_area_ratio = 0.6;            // AE/A0 (chord estimates)
};

class PropellerModel {
 public:
  virtual ~PropellerModel() = default;
  virtual std::string name() const = 0;

  // Loads at one time step. `active` false (before the activation time):
  // no load, but the inflow channels are still reported.
  virtual Result<PropellerLoads> solve(const InflowConditions& conditions, const SpeedGovernor& governor,
                                       bool active) = 0;

  // Model-specific output channels (e.g. per-blade loads) and their values
  // for the last solve(), appended in channel order.
  virtual std::vector<ChannelInfo> extra_channels() const { return {}; }
  virtual void append_extra_values(std::vector<double>& /*row*/) const {}
  // The body force the model applies to the water at its last solve(), per
  // cell (the AD's Goldstein field; empty for models without one).
  virtual std::vector<CellForce> force_field(const RigidBodyState& /*pose*/) const { return {}; }
  // Summary facts the model wants stated (e.g. "eta_R = 1 by construction").
  virtual std::vector<std::string> notes() const { return {}; }

  // Points (with weights) over which the model samples the inflow; the
  // nominal wake shape is scaled so that its weighted mean over them equals
  // the effective wake fraction.
  virtual void disk_sample_points(std::vector<DiskPoint>& points, std::vector<double>& weights) const = 0;

  // Warm-start and filter state, for checkpoints. load_state is DataLoss,
  // naming what is wrong, for truncated state or state of another shape.
  virtual void save_state(StateWriter& out) const = 0;
  virtual Status load_state(StateReader& in) = 0;
};

// What a model's default time step may depend on (the case gives no
// numerics.time_step_s).
struct TimeStepInputs {
  std::optional<double> angle_increment_deg;  // numerics.angle_increment_deg
  double fixed_rps = 0;                       // the governor's rate when fixed, else 0
  double speed_mps = 0;
  double wake_fraction = 0;
  double diameter_m = 0;
};

// A model's own default step, and the estimated input the summary lists.
struct ModelTimeStep {
  double time_step_s = 0;
  std::optional<EstimatedInput> estimate;
};

class PropellerModelRegistry {
 public:
  using Factory = std::function<Result<std::unique_ptr<PropellerModel>>(const PropellerModelContext&)>;
  // nullopt: the model takes the sea's default step (simulation/case_model.cc).
  using DefaultTimeStep = std::function<std::optional<ModelTimeStep>(const TimeStepInputs&)>;
  static bool add(const std::string& name, Factory factory, DefaultTimeStep default_time_step = {});
  static Result<std::unique_ptr<PropellerModel>> create(const std::string& name, const PropellerModelContext& context);
  // The step model `name` needs (nullopt for an unknown name or a model
  // without a rule of its own).
  static std::optional<ModelTimeStep> default_time_step(const std::string& name, const TimeStepInputs& inputs);
  static std::vector<std::string> names();
};

}  // namespace seaprop
