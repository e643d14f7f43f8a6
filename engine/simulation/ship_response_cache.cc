#include "engine/simulation/ship_response_cache.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include <vector>

#include "engine/seakeeping/case_hull_surface.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {

// One key's model, built by the first caller, and its responses per list of
// frequencies (a run asks once, for its wave components).
struct ShipResponseCache::Entry {
  std::mutex mutex;  // held while the model is built or a response solved
  bool built = false;
  Status status = Status::ok();
  std::shared_ptr<const ShipResponseModel> model;  // null: the spec needs none
  std::map<std::vector<double>, std::vector<ShipResponseAtFrequency>> responses;
};

namespace {

// Deterministic bytes of what the seakeeping reads of a spec (header comment).
std::string seakeeping_key(const v1::CaseSpec& spec, const ShipResponseContext& context) {
  v1::CaseSpec part;
  *part.mutable_fluid() = spec.fluid();
  *part.mutable_hull() = spec.hull();
  *part.mutable_motions() = spec.motions();
  if (spec.has_environment() && spec.environment().has_calm()) *part.mutable_environment() = spec.environment();
  const v1::Operation& op = spec.operation();
  v1::Operation& speed = *part.mutable_operation();
  switch (op.speed_case()) {
    case v1::Operation::kSpeedMps:
      speed.set_speed_mps(op.speed_mps());
      break;
    case v1::Operation::kSpeedKn:
      speed.set_speed_kn(op.speed_kn());
      break;
    case v1::Operation::kFroudeNumber:
      speed.set_froude_number(op.froude_number());
      break;
    case v1::Operation::SPEED_NOT_SET:
      break;
  }
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream out(&stream);
    out.SetSerializationDeterministic(true);
    part.SerializeToCodedStream(&out);
  }
  return context.case_directory.string() + '\0' + bytes;
}

// The model handed to one Simulation: the cached one, with its responses
// looked up before they are solved.
class SharedShipResponse final : public ShipResponseModel {
 public:
  SharedShipResponse(std::shared_ptr<ShipResponseCache::Entry> entry, std::mutex* counts_mutex,
                     ShipResponseCache::Counts* counts)
      : entry_(std::move(entry)), counts_mutex_(counts_mutex), counts_(counts) {}

  Result<std::vector<ShipResponseAtFrequency>> response(const std::vector<double>& omegas) const override {
    std::lock_guard lock(entry_->mutex);
    auto it = entry_->responses.find(omegas);
    const bool reused = it != entry_->responses.end();
    {
      std::lock_guard count_lock(*counts_mutex_);
      ++(reused ? counts_->responses_reused : counts_->responses_solved);
    }
    if (reused) return it->second;
    ASSIGN_OR_RETURN(auto rows, entry_->model->response(omegas));
    entry_->responses.emplace(omegas, rows);
    return rows;
  }
  Eigen::Vector3d centre_of_gravity_m() const override { return entry_->model->centre_of_gravity_m(); }
  bool has_motions() const override { return entry_->model->has_motions(); }
  std::vector<std::string> notes() const override { return entry_->model->notes(); }

 private:
  std::shared_ptr<ShipResponseCache::Entry> entry_;
  std::mutex* counts_mutex_;
  ShipResponseCache::Counts* counts_;
};

}  // namespace

ShipResponseCache::ShipResponseCache() = default;
ShipResponseCache::~ShipResponseCache() = default;

SimulationOptions ShipResponseCache::options(const ShipResponseContext& context) {
  SimulationOptions o;
  o.ship_response_context = context;
  o.ship_response_factory = [this](const v1::CaseSpec& spec, const ShipResponseContext& c) { return model(spec, c); };
  return o;
}

std::shared_ptr<ShipResponseCache::Entry> ShipResponseCache::entry(const std::string& key, bool* created) {
  std::lock_guard lock(mutex_);
  auto& e = entries_[key];
  *created = e == nullptr;
  if (!e) e = std::make_shared<Entry>();
  return e;
}

Result<std::shared_ptr<const CaseHullSurface>> ShipResponseCache::hull_surface(const v1::CaseSpec& spec,
                                                                               const ShipResponseContext& context) {
  const v1::HullGeometry& g = spec.motions().geometry();
  if (!spec.has_motions() || !(g.has_stl() || g.has_offsets())) return std::shared_ptr<const CaseHullSurface>{};
  v1::CaseSpec part;  // what load_case_hull_surface reads
  *part.mutable_motions()->mutable_geometry() = g;
  part.mutable_hull()->set_scale_ratio(spec.hull().scale_ratio());
  part.mutable_hull()->set_lpp_m(spec.hull().lpp_m());
  part.mutable_hull()->set_draught_aft_m(spec.hull().draught_aft_m());
  part.mutable_hull()->set_draught_fore_m(spec.hull().draught_fore_m());
  const std::string key = seakeeping_key(part, context);
  std::lock_guard lock(surfaces_mutex_);
  auto& surface = surfaces_[key];
  if (!surface) {
    ASSIGN_OR_RETURN(CaseHullSurface loaded, load_case_hull_surface(spec, context));
    surface = std::make_shared<const CaseHullSurface>(std::move(loaded));
  }
  return surface;
}

Result<std::unique_ptr<ShipResponseModel>> ShipResponseCache::model(const v1::CaseSpec& spec,
                                                                    const ShipResponseContext& context) {
  bool created = false;
  auto e = entry(seakeeping_key(spec, context), &created);
  {
    std::lock_guard lock(e->mutex);
    if (!e->built) {
      auto built = build_ship_response_model(spec, context);
      e->built = true;
      if (built.is_ok())
        e->model = std::shared_ptr<const ShipResponseModel>(std::move(*built));
      else
        e->status = built.status();
    }
    std::lock_guard count_lock(mutex_);
    ++(created ? counts_.models_built : counts_.models_reused);
  }
  if (!e->status.is_ok()) return e->status;
  if (!e->model) return std::unique_ptr<ShipResponseModel>{};
  return std::unique_ptr<ShipResponseModel>(std::make_unique<SharedShipResponse>(e, &mutex_, &counts_));
}

ShipResponseCache::Counts ShipResponseCache::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

}  // namespace seaprop
