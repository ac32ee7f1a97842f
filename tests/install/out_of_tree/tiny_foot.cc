// A minimal third-party skate model: a point foot whose radius comes from the config.
#include "skate/config/parameter_reader.h"
#include "skate/plugin/plugin_abi.h"
#include "skate/plugin/skate_model.h"

namespace oot {

class TinyFoot final : public skate::SkateModel {
 public:
  void Configure(const skate::PluginContext& context) override {
    skate::SkatePrimitive sphere;
    sphere.kind = skate::SkatePrimitive::Kind::kSphere;
    sphere.radius = context.params->GetDouble("radius", 0.01, 0.001, 0.1, "m");
    geometry_.primitives = {sphere};
  }
  const skate::SkateGeometry& Geometry() const override { return geometry_; }
  skate::ContactFrame ComputeContact(const Eigen::Isometry3d& X_IF, const Eigen::Matrix3d&,
                                     const skate::TerrainPlane& terrain,
                                     skate::LegPhase) const override {
    skate::ContactFrame c;
    c.p_IWi_I = X_IF.translation() - geometry_.primitives[0].radius * terrain.n_I;
    return c;
  }
  void ComputeConstraintRows(skate::LegPhase, const Eigen::Matrix3d& R_CT,
                             skate::ContactConstraintRows* rows) const override {
    rows->Clear();
    rows->AddInequality(-R_CT.col(2), 0.0);  // unilateral contact only
  }
  bool GlidesIn(skate::LegPhase) const override { return false; }

 private:
  skate::SkateGeometry geometry_;
};

}  // namespace oot

SKATE_PLUGIN_LIBRARY("oot_feet", SKATE_PLUGIN_CLASS(oot::TinyFoot, "oot::TinyFoot"))
