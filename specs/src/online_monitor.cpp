#include <algorithm>

#include "compiled_spec.hpp"
#include "trady/specs/spec.hpp"

namespace trady::specs {

struct OnlineMonitor::State {
  Spec spec;
  std::vector<detail::PastOperator> past;  ///< one per node (used by H, O and S nodes)
  std::vector<double> values;              ///< every node's robustness at the latest sample
  std::vector<double> stack;
};

namespace {

const Formula* first_future(const Formula& f) {
  if (is_future(f.kind)) return &f;
  for (const auto& o : f.operands) {
    if (const Formula* g = first_future(o)) return g;
  }
  return nullptr;
}

}  // namespace

OnlineMonitor::OnlineMonitor(const Spec& spec) {
  if (const Formula* f = first_future(spec.formula())) {
    const char* op = f->kind == Formula::Kind::kAlways ? "G" : f->kind == Formula::Kind::kEventually ? "F" : "U";
    throw SpecError(spec.text(), f->position,
                    std::string("an online monitor sees only the past: the future operator ") + op +
                        " cannot be decided sample by sample; use H, O and S (e.g. H[0, 1] instead of G[0, 1])");
  }
  const auto& c = spec.compiled();
  state_ = std::make_unique<State>(State{
      spec, {}, std::vector<double>(c.nodes.size()), std::vector<double>(static_cast<std::size_t>(c.stack_depth) + 1)});
  for (const auto& node : c.nodes)
    state_->past.emplace_back(is_past(node.kind) ? node.kind : Formula::Kind::kHistorically, node.window);
}

OnlineMonitor::~OnlineMonitor() = default;
OnlineMonitor::OnlineMonitor(OnlineMonitor&&) noexcept = default;
OnlineMonitor& OnlineMonitor::operator=(OnlineMonitor&&) noexcept = default;

const Spec& OnlineMonitor::spec() const { return state_->spec; }

void OnlineMonitor::reset() noexcept {
  for (auto& p : state_->past) p.reset();
}

double OnlineMonitor::update(const SpecSample& sample) {
  State& s = *state_;
  const auto& c = s.spec.compiled();
  for (std::size_t k = 0; k < c.nodes.size(); ++k) {
    const detail::Node& node = c.nodes[k];
    const double a = node.left >= 0 ? s.values[static_cast<std::size_t>(node.left)] : 0.0;
    const double b = node.right >= 0 ? s.values[static_cast<std::size_t>(node.right)] : 0.0;
    double& out = s.values[k];
    switch (node.kind) {
      case Formula::Kind::kTrue:
        out = kUnbounded;
        break;
      case Formula::Kind::kFalse:
        out = -kUnbounded;
        break;
      case Formula::Kind::kCompare:
      case Formula::Kind::kInLocation:
      case Formula::Kind::kEvent:
        out = detail::atom_robustness(c, c.atoms[static_cast<std::size_t>(node.atom)], sample, s.stack.data());
        break;
      case Formula::Kind::kNot:
        out = -a;
        break;
      case Formula::Kind::kAnd:
        out = std::min(a, b);
        break;
      case Formula::Kind::kOr:
        out = std::max(a, b);
        break;
      case Formula::Kind::kImplies:
        out = std::max(-a, b);
        break;
      case Formula::Kind::kIff:
        out = std::min(std::max(-a, b), std::max(a, -b));
        break;
      default:  // H, O, S (the constructor refused the future operators)
        out = s.past[k].update(sample.time_s, a, b);
    }
  }
  return s.values.back();
}

}  // namespace trady::specs
