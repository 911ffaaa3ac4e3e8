#include "model_commands.hpp"

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <stdexcept>

#include "gnuplot_text.hpp"
#include "interrupts.hpp"
#include "model_files.hpp"
#include "run_warnings.hpp"
#include "simulate_command.hpp"
#include "text_table.hpp"
#include "trady/automata/atomic_file.hpp"
#include "trady/automata/simulator.hpp"
#include "trady/automata/text_format.hpp"
#include "trady/automata/trace_io.hpp"
#include "trady/examples/registry.hpp"
#include "trady/robot/mission_model.hpp"
#include "trady/scenarios/scenario.hpp"
#include "trady/specs/spec.hpp"
#include "trady/verification/model_properties.hpp"

namespace trady::cli {
namespace {

constexpr int kExitSpecFailed = 1;

// The specs of --spec and --spec-file, each checked against the model's default automaton; an
// error names where the spec came from.
std::vector<std::string> gather_specs(const Model& model, const ModelCommandOptions& options, bool required) {
  struct Origin {
    std::string text;
    std::string where;
  };
  std::vector<Origin> all;
  for (std::size_t k = 0; k < options.specs.size(); ++k) {
    all.push_back({options.specs[k], "--spec " + std::to_string(k + 1)});
  }
  if (!options.spec_file.empty()) {
    for (const auto& [line, text] : read_spec_file(options.spec_file)) {
      all.push_back({text, options.spec_file + ":" + std::to_string(line)});
    }
  }
  if (required && all.empty()) {
    throw std::invalid_argument(
        "give the specs to check: --spec 'FORMULA' (repeatable) or --spec-file FILE; e.g. "
        "--spec 'G(x >= 0)'");
  }
  const HybridAutomaton automaton = model.build(model.defaults());
  std::vector<std::string> texts;
  for (const auto& o : all) {
    try {
      (void)specs::Spec::parse(o.text, automaton);
    } catch (const specs::SpecError& e) {
      throw std::invalid_argument(o.where + ": " + e.what());
    }
    texts.push_back(o.text);
  }
  return texts;
}

CampaignPlan plan_of(const Model& model, const ModelCommandOptions& options) {
  return options.plan_path.empty() ? CampaignPlan{} : read_plan_file(options.plan_path, model);
}

std::string parameters_text(const Model& model, const ParameterValues& values) {
  std::string s;
  for (std::size_t i = 0; i < model.parameters.size(); ++i) {
    s += (s.empty() ? "" : ", ") + model.parameters[i].name + " = " + format_number(values[i]);
    if (!model.parameters[i].unit.empty()) s += " " + model.parameters[i].unit;
  }
  return s.empty() ? "(none)" : s;
}

std::string inputs_text(const InputTimeline& inputs) {
  std::string s;
  for (const auto& e : inputs) {
    std::string args;
    for (double a : e.arguments) args += (args.empty() ? "" : ", ") + format_number(a);
    s += (s.empty() ? "" : "; ") + e.input + "(" + args + ") at " + format_number(e.time_s) + " s";
  }
  return s.empty() ? "(none)" : s;
}

// Where a command's counterexamples go: --out, or one fresh directory under the system's temporary
// one (made at the first counterexample, shared by the others).
std::filesystem::path counterexample_directory(const ModelCommandOptions& options) {
  if (!options.output_directory.empty()) return options.output_directory;
  static std::string made;
  if (made.empty()) {
    std::string pattern = (std::filesystem::temp_directory_path() / "trady-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory " + pattern);
    made = pattern;
  }
  return made;
}

std::string replay_command(const Model& model, const std::filesystem::path& file, const std::string& spec) {
  return "trady simulate " + model.name + " --run " + shell_quoted(file.string()) + " --spec " + shell_quoted(spec);
}

std::filesystem::path write_counterexample(const Model& model, const ModelCommandOptions& options, const RunDraw& draw,
                                           const std::string& spec, const std::string& file_name,
                                           const std::string& comment) {
  const std::filesystem::path dir = counterexample_directory(options);
  RunFile run;
  run.model = model.name;
  run.draw = draw;
  run.end_time_s = options.end_time_s;
  run.specs = {spec};
  write_file_atomically(dir / file_name, run_file_text(model, run, comment));
  // Shown under the directory's final name (a staged --out is renamed into place at the end).
  return (options.shown_directory.empty() ? dir : std::filesystem::path(options.shown_directory)) / file_name;
}

void print_outcomes(std::ostream& out, const std::vector<std::string>& specs,
                    const std::vector<SpecOutcome>& outcomes) {
  TextTable table(
      {"spec", "holds", "robustness", "worst at [s]"},
      {TextTable::Align::kLeft, TextTable::Align::kLeft, TextTable::Align::kRight, TextTable::Align::kRight});
  for (std::size_t k = 0; k < specs.size(); ++k) {
    table.add_row({specs[k], outcomes[k].satisfied ? "yes" : "NO", format_number(outcomes[k].robustness),
                   format_number(outcomes[k].witness_time_s)});
  }
  table.print(out);
}

}  // namespace

const ModelRegistry& command_models() {
  static const ModelRegistry registry = [] {
    ModelRegistry r;
    examples::register_examples(r);
    r.add(mission_model(default_scenario()));  // the embedded default scenario; a scenario file: scenario_model()
    return r;
  }();
  return registry;
}

const Model* model_named(const std::string& argument) { return command_models().find(argument); }

Model scenario_model(const std::string& path) {
  return path.empty() ? *command_models().find("mission") : mission_model(load_scenario(path), "mission");
}

static int run_model_simulate_into(const Model& model, const ModelCommandOptions& options, std::ostream& out,
                                   std::ostream& err) {
  RunDraw draw;
  draw.parameters = model.defaults();
  std::optional<double> end_time_s = options.end_time_s;
  std::vector<std::string> specs = gather_specs(model, options, false);
  if (!options.run_path.empty()) {
    RunFile run = read_run_file(options.run_path, model);
    draw = std::move(run.draw);
    if (!end_time_s) end_time_s = run.end_time_s;
    if (options.specs.empty() && options.spec_file.empty()) specs = run.specs;  // the file's own, unless given
  }
  draw.parameters = apply_parameter_assignments(model, draw.parameters, options.params);

  const ModelRun run = run_model(model, draw, specs, end_time_s, /*keep_trace=*/true);
  const HybridAutomaton automaton = model.build(draw.parameters);
  out << "model " << model.name << ": status " << to_string(run.result.status)
      << " at t = " << format_number(run.result.final_time_s) << " s in "
      << automaton.location(run.result.final_location).name << " after " << run.result.events.size() << " jump"
      << (run.result.events.size() == 1 ? "" : "s") << '\n';
  out << "parameters: " << parameters_text(model, draw.parameters) << '\n';
  out << "inputs:     " << inputs_text(draw.inputs) << (model.base_inputs ? " (besides the model's own)" : "") << '\n';
  if (draw.seed != 0) out << "seed:       " << draw.seed << '\n';
  if (!run.result.message.empty()) out << "message:    " << run.result.message << '\n';
  if (!run.result.events.empty()) {
    out << '\n';
    TextTable events({"time [s]", "from", "to", "label"}, {TextTable::Align::kRight});
    const std::size_t shown = std::min<std::size_t>(run.result.events.size(), 40);
    for (std::size_t i = 0; i < shown; ++i) {
      const EventRecord& e = run.result.events[i];
      events.add_row(
          {format_number(e.time_s), automaton.location(e.from).name, automaton.location(e.to).name, e.label});
    }
    events.print(out);
    if (shown < run.result.events.size()) out << "  … " << run.result.events.size() - shown << " more in events.csv\n";
  }
  print_warnings(err, run.result.warnings);
  bool all = true;
  if (!specs.empty()) {
    out << '\n';
    print_outcomes(out, specs, run.outcomes);
    for (const auto& o : run.outcomes) all = all && o.satisfied;
  }
  if (!options.output_directory.empty()) {
    write_result_files(options.output_directory, automaton, run.result);
    out << "wrote trace.csv, events.csv and result.json to " << options.shown_directory << '\n';
  }
  return all ? 0 : kExitSpecFailed;
}

static int run_model_verify_into(const Model& model, const ModelCommandOptions& options, std::ostream& out,
                                 std::ostream& err) {
  if (!options.properties && !options.runs) {
    throw std::invalid_argument("verify " + model.name +
                                " needs a mode: --properties (a stateful property test of the specs) or --runs N "
                                "(a Monte Carlo campaign)");
  }
  const std::vector<std::string> specs = gather_specs(model, options, true);
  int code = 0;
  if (options.properties) {
    ModelPropertyOptions p;
    p.check.seed = options.seed;
    p.check.cases = static_cast<int>(options.cases);
    p.max_inputs = options.max_inputs;
    p.end_time_s = options.end_time_s;
    const ModelPropertyResult r = check_model_properties(model, specs, p);
    out << "properties of " << model.name << " (" << specs.size() << " spec" << (specs.size() == 1 ? "" : "s")
        << ", seed " << options.seed << "): " << to_string(r.check.verdict) << " after " << r.check.cases_passed
        << " case" << (r.check.cases_passed == 1 ? "" : "s") << '\n';
    if (r.counterexample) {
      const std::string& spec = specs[r.failed_spec];
      out << "  shrunk in " << r.check.shrinks << " steps to a run that breaks '" << spec << "' (robustness "
          << format_number(r.counterexample_robustness) << "):\n";
      out << "  parameters: " << parameters_text(model, r.counterexample->parameters) << '\n';
      out << "  inputs:     " << inputs_text(r.counterexample->inputs) << '\n';
      const auto file = write_counterexample(model, options, *r.counterexample, spec, "counterexample.yaml",
                                             "the shrunk counterexample of `trady verify " + model.name +
                                                 " --properties --seed " + std::to_string(options.seed) + "`");
      out << "  written to " << file.string() << "\n  replay: " << replay_command(model, file, spec) << '\n';
      code = kExitSpecFailed;
    } else if (!r.check.passed()) {
      out << "  " << r.check.message << '\n';
      code = kExitSpecFailed;
    }
  }
  if (options.runs) {
    ModelCampaignOptions c;
    c.runs = *options.runs;
    c.seed = options.seed;
    c.jobs = options.jobs;
    c.end_time_s = options.end_time_s;
    if (options.theta) c.sprt = SprtOptions{*options.theta};
    const CampaignPlan plan = plan_of(model, options);
    const InterruptRequests interrupts;  // Ctrl-C: no new run starts; the finished ones are reported
    c.stop_requested = [] { return InterruptRequests::requested(); };
    const ModelCampaignResult r = run_model_campaign(model, specs, plan, c);
    if (r.interrupted) {
      err << "trady: interrupted: " << r.records.size() << " of " << r.runs
          << " runs finished; the report and runs.csv cover those\n";
      code = kExitInterrupted;
    }
    out << "campaign of " << model.name << ": " << r.records.size() << " runs, seed " << r.seed << ", "
        << format_fixed(r.wall_time_s, 2) << " s (" << format_fixed(r.records.size() / std::max(r.wall_time_s, 1e-9), 1)
        << " runs/s)\n";
    TextTable table(
        {"spec", "held", "rate", "Wilson 95 %", "Clopper–Pearson 95 %", "worst robustness", "run"},
        {TextTable::Align::kLeft, TextTable::Align::kRight, TextTable::Align::kRight, TextTable::Align::kLeft,
         TextTable::Align::kLeft, TextTable::Align::kRight, TextTable::Align::kRight});
    const auto interval = [](const BinomialInterval& i) {
      return "[" + format_fixed(i.lower, 4) + ", " + format_fixed(i.upper, 4) + "]";
    };
    for (const SpecSummary& s : r.summaries) {
      table.add_row({s.spec, std::to_string(s.satisfied) + "/" + std::to_string(s.runs),
                     format_fixed(static_cast<double>(s.satisfied) / static_cast<double>(std::max(1L, s.runs)), 4),
                     interval(s.wilson), interval(s.clopper_pearson), format_number(s.worst_robustness),
                     std::to_string(s.worst_run)});
    }
    table.print(out);
    std::map<std::string, long> statuses;
    for (const auto& rec : r.records) ++statuses[std::string(to_string(rec.status))];
    out << "  run statuses:";
    for (const auto& [status, n] : statuses) out << " " << status << " " << n;
    out << '\n';
    for (std::size_t k = 0; k < r.summaries.size(); ++k) {
      const SpecSummary& s = r.summaries[k];
      if (s.sprt) {
        out << "  SPRT for '" << s.spec << "': P(holds) ≥ " << format_number(options.theta.value_or(0.0)) << "? "
            << to_string(s.sprt->decision) << " after " << s.sprt->runs_used << " runs\n";
      }
      if (s.satisfied == s.runs) continue;
      const ModelRunRecord& worst = r.records[static_cast<std::size_t>(
          std::find_if(r.records.begin(), r.records.end(), [&](const auto& x) { return x.index == s.worst_run; }) -
          r.records.begin())];
      const auto file = write_counterexample(
          model, options, worst.draw, s.spec, "worst_" + std::to_string(k + 1) + ".yaml",
          "the worst run of spec " + std::to_string(k + 1) + " in `trady verify " + model.name + " --runs " +
              std::to_string(*options.runs) + " --seed " + std::to_string(options.seed) + "`");
      out << "  spec " << k + 1 << " fails in " << s.runs - s.satisfied << " run"
          << (s.runs - s.satisfied == 1 ? "" : "s") << "; the worst (run " << s.worst_run << ") is " << file.string()
          << "\n  replay: " << replay_command(model, file, s.spec) << '\n';
      if (code == 0) code = kExitSpecFailed;
    }
    if (!options.output_directory.empty()) {
      std::string csv = "index,status,final_time_s,jumps";
      for (const auto& p : model.parameters) csv += "," + csv_cell(p.name);
      csv += ",inputs";
      for (std::size_t k = 0; k < specs.size(); ++k) csv += ",robustness_" + std::to_string(k + 1);
      csv += '\n';
      for (const auto& rec : r.records) {
        csv += std::to_string(rec.index) + "," + std::string(to_string(rec.status)) + "," +
               format_number(rec.final_time_s) + "," + std::to_string(rec.jumps);
        for (double v : rec.draw.parameters) csv += "," + format_number(v);
        csv += "," + csv_cell(inputs_text(rec.draw.inputs));
        for (const auto& o : rec.outcomes) csv += "," + format_number(o.robustness);
        csv += '\n';
      }
      write_file_atomically(std::filesystem::path(options.output_directory) / "runs.csv", csv);
      out << "wrote runs.csv to " << options.shown_directory << '\n';
    }
  }
  (void)err;
  return code;
}

static int run_model_falsify_into(const Model& model, const ModelCommandOptions& options, std::ostream& out,
                                  std::ostream& err) {
  const std::vector<std::string> specs = gather_specs(model, options, true);
  if (specs.size() != 1)
    throw std::invalid_argument("falsify takes one spec (--spec 'FORMULA'), got " + std::to_string(specs.size()));
  ModelFalsificationOptions f;
  f.evaluations = options.evaluations;
  f.global_share = options.global_share;
  f.seed = options.seed;
  f.end_time_s = options.end_time_s;
  if (!options.minimise.empty()) f.minimise_dimension = options.minimise;
  const ModelFalsificationResult r = falsify_model(model, specs[0], plan_of(model, options), f);
  out << "falsification of '" << r.spec << "' on " << model.name << " over " << join(r.dimensions) << ":\n";
  out << "  " << r.evaluations << " runs (" << r.global_evaluations << " global CRS2-LM, then COBYLA), seed "
      << options.seed << '\n';
  out << "  robustness at the plan's centre " << format_number(r.nominal_robustness) << ", lowest found "
      << format_number(r.best_robustness) << '\n';
  out << "  at parameters: " << parameters_text(model, r.best.parameters) << '\n';
  out << "     inputs:     " << inputs_text(r.best.inputs) << '\n';
  const bool falsified = r.best_robustness < 0.0;
  if (r.boundary) {
    out << "  smallest violating " << r.boundary->dimension << ": " << format_number(r.boundary->violating)
        << " (robustness " << format_number(r.boundary->robustness) << "); it holds at "
        << format_number(r.boundary->holding) << " (" << r.boundary->evaluations << " more runs, bisection)\n";
  } else if (!options.minimise.empty()) {
    out << "  no counterexample, so no smallest violating " << options.minimise << '\n';
  }
  const RunDraw& shown = r.boundary ? r.boundary->draw : r.best;
  const auto file =
      write_counterexample(model, options, shown, r.spec, falsified ? "counterexample.yaml" : "worst_case.yaml",
                           "the lowest robustness `trady falsify " + model.name + "` found");
  out << "  " << (falsified ? "counterexample" : "no counterexample; the closest run") << " written to "
      << file.string() << "\n  replay: " << replay_command(model, file, r.spec) << '\n';
  (void)err;
  return falsified ? kExitSpecFailed : 0;
}

namespace {

// Runs `command` with --out staged: its files go into a fresh sibling directory that replaces
// --out as a whole once the command has written everything (whatever its exit code); an error
// leaves --out untouched and the partial files in "OUT.incomplete-XXXXXX".
template <typename Command>
int staged(const Model& model, const ModelCommandOptions& options, bool specs_required, Command command) {
  // Bad input fails before anything is created beside --out.
  (void)gather_specs(model, options, specs_required);
  if (!options.plan_path.empty()) (void)read_plan_file(options.plan_path, model);
  if (!options.run_path.empty()) (void)read_run_file(options.run_path, model);
  if (options.output_directory.empty()) return command(options);
  StagedDirectory directory(options.output_directory);
  ModelCommandOptions into = options;
  into.output_directory = directory.path().string();
  into.shown_directory = options.output_directory;
  const int code = command(into);
  directory.commit();
  return code;
}

}  // namespace

int run_model_simulate(const Model& model, const ModelCommandOptions& options, std::ostream& out, std::ostream& err) {
  return staged(model, options, false,
                [&](const ModelCommandOptions& o) { return run_model_simulate_into(model, o, out, err); });
}

int run_model_verify(const Model& model, const ModelCommandOptions& options, std::ostream& out, std::ostream& err) {
  return staged(model, options, true,
                [&](const ModelCommandOptions& o) { return run_model_verify_into(model, o, out, err); });
}

int run_model_falsify(const Model& model, const ModelCommandOptions& options, std::ostream& out, std::ostream& err) {
  return staged(model, options, true,
                [&](const ModelCommandOptions& o) { return run_model_falsify_into(model, o, out, err); });
}

}  // namespace trady::cli
