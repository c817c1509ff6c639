// The only translation unit that instantiates control::Core: it is the heaviest template in
// the tree, so it is compiled once here for every profile.
#include "firmware/control/core.hpp"
#include "firmware/profiles/profiles.hpp"
#include "host_sim/controller.hpp"

namespace teleop::host_sim {

namespace {
template <class Profile>
class CoreController final : public Controller {
 public:
  explicit CoreController(double time_limit_s)
      : core_(Profile::kDefaultParams, control::CoreConfig{time_limit_s}) {}
  ControlOutput step(const io::OperatorInput<double>& in,
                     const io::RobotState<double>& state) override {
    const control::Output<double> o = core_.step(in, state);
    return ControlOutput{o.command, o.status, o.record};
  }
  double period_s() const override { return core_.period_s(); }
  const robots::RobotSpec& spec() const override { return Profile::kSpec; }

 private:
  control::Core<double, Profile> core_;
};
}  // namespace

std::vector<std::string> profile_names() {
  return {"tiago", "g1"};
}

std::unique_ptr<Controller> make_core_controller(const std::string& profile, double time_limit_s) {
  if (profile == "tiago") {
    return std::make_unique<CoreController<profiles::TiagoProfile>>(time_limit_s);
  }
  if (profile == "g1") {
    return std::make_unique<CoreController<profiles::G1Profile>>(time_limit_s);
  }
  return nullptr;
}

}  // namespace teleop::host_sim
