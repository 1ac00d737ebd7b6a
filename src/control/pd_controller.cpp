#include "control/pd_controller.h"

#include "control/afc.h"

namespace xquad {
namespace {

// `controller` keys of pd.
struct PdConfig {
  PdGains gains;

  template <class Self, class F>
  static void Fields(Self& s, F&& f) {
    PdGains::Fields(s.gains, f);
  }
};

class PdParams final : public ControllerParams {
 public:
  explicit PdParams(const PdConfig& c) : config_(c) {}
  Json ToJson() const override { return Encode(config_); }
  std::unique_ptr<Controller> Make(const ControllerContext& c) const override {
    return std::make_unique<PdController>(c, config_.gains);
  }

 private:
  PdConfig config_;
};

}  // namespace

PdController::PdController(const ControllerContext& c, const PdGains& gains)
    : context_(c), gains_(gains), mixer_(c.airframe) {}

const ControlOutput& PdController::Update(const ControlInput& in) {
  out_.cmd = PdWrench(gains_, context_.airframe, context_.altitude_hold, in.measured, in.reference);
  const MixResult mix = mixer_.Mix(out_.cmd);
  out_.w_radps = mix.w_radps;
  out_.saturated = mix.saturated;
  return out_;
}

std::vector<std::string> PdController::signal_names() const { return AfcSignalNames(); }

ControllerRow PdControllerRow() {
  return {"pd", "PD per axis on the attitude error, derivative on the body rate (Tamami et al. 2014, Table 2 gains)",
          [] {
            std::vector<std::string> keys;
            CollectKeyPaths<PdConfig>("", &keys);
            return keys;
          },
          [](const Decoder& d, const YAML::Node& n, const std::string& path,
             const Airframe&) -> std::shared_ptr<const ControllerParams> {
            PdConfig c;
            d.Decode(n, path, c);
            return std::make_shared<PdParams>(c);
          }};
}

}  // namespace xquad
