#include "control/pd_afc_controller.h"

#include "control/paper_afc_controller.h"
#include "control/torque_afc_controller.h"

namespace xquad {
namespace {

// `controller` keys of pd_afc.
struct PdAfcConfig {
  PdGains gains;
  AfcConfig afc;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    PdGains::Fields(s.gains, f);
    f("afc", s.afc);
  }
};

class PdAfcParams final : public ControllerParams {
 public:
  explicit PdAfcParams(const PdAfcConfig& c) : config_(c) {}
  Json ToJson() const override { return Encode(config_); }
  std::unique_ptr<Controller> Make(const ControllerContext& c) const override {
    if (config_.afc.form == AfcForm::kPaper) return std::make_unique<PaperAfcController>(c, config_.gains, config_.afc);
    return std::make_unique<TorqueAfcController>(c, config_.gains, config_.afc);
  }

 private:
  PdAfcConfig config_;
};

std::shared_ptr<const ControllerParams> Decode(const Decoder& d, const YAML::Node& n, const std::string& path,
                                               const Airframe& a) {
  PdAfcConfig c;
  d.Decode(n, path, c);
  const AfcConfig& afc = c.afc;
  const std::string at = JoinPath(path, "afc");
  if (!(afc.csens >= 0.0 && afc.csens <= 1.0)) {
    d.Fail(JoinPath(at, "csens"), fmt::format("must lie in [0, 1] (got {})", afc.csens));
  }
  if (!(afc.gain >= 0.0 && afc.gain <= 1.0))
    d.Fail(JoinPath(at, "gain"), fmt::format("must lie in [0, 1] (got {})", afc.gain));
  if (!(afc.inertia_scale > 0.0)) {
    d.Fail(JoinPath(at, "inertia_scale"), fmt::format("must be > 0 (got {})", afc.inertia_scale));
  }
  if (!(afc.filter_hz >= 0.0)) d.Fail(JoinPath(at, "filter_hz"), fmt::format("must be >= 0 (got {})", afc.filter_hz));
  if (afc.form == AfcForm::kPaper && (RotorCount(a) != 4 || !a.rotors.empty() || a.layout != Layout::kX4)) {
    d.Fail(JoinPath(at, "form"),
           "the paper form is defined for the x4 layout only (eq. 21 sums four rotors' speeds); use form: torque");
  }
  return std::make_shared<PdAfcParams>(c);
}

}  // namespace

ControllerRow PdAfcControllerRow() {
  return {"pd_afc",
          "PD + Active Force Control: afc.form paper (Tamami et al. 2014 eqs. 19-23, x4 only) or torque "
          "(Hewit-Burdess; INDI at gain 1)",
          [] {
            std::vector<std::string> keys;
            CollectKeyPaths<PdAfcConfig>("", &keys);
            return keys;
          },
          Decode};
}

}  // namespace xquad
