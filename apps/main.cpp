// The `trady` command-line tool: the shipped examples and their graphs, the rotor configuration,
// the closed-loop flight experiments, assembly/disassembly missions from YAML scenarios, their verification, and their
// deployment through the HAL.

#include <exception>
#include <iostream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "deploy_command.hpp"
#include "example_command.hpp"
#include "experiment_command.hpp"
#include "falsify_command.hpp"
#include "graph_command.hpp"
#include "reproduce_command.hpp"
#include "rotors_command.hpp"
#include "scenario_command.hpp"
#include "simulate_command.hpp"
#include "verify_command.hpp"

#ifndef TRADY_VERSION
#define TRADY_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  CLI::App app{"trady: hybrid automata — event-accurate simulation and graph analyses", "trady"};
  app.set_version_flag("--version", std::string("trady ") + TRADY_VERSION);
  app.require_subcommand(1);

  trady::cli::ExampleCommandOptions example_options;
  trady::cli::GraphCommandOptions graph_options;
  CLI::App* example = trady::cli::add_example_command(app, example_options);
  CLI::App* graph = trady::cli::add_graph_command(app, graph_options);
  trady::cli::RotorsCommandOptions rotors_options;
  const trady::cli::RotorsCommand rotors = trady::cli::add_rotors_command(app, rotors_options);
  trady::cli::ExperimentCommandOptions experiment_options;
  const trady::cli::ExperimentCommand experiment = trady::cli::add_experiment_command(app, experiment_options);
  trady::cli::ReproduceCommandOptions reproduce_options;
  CLI::App* const reproduce = trady::cli::add_reproduce_command(app, reproduce_options);
  trady::cli::SimulateCommandOptions simulate_options;
  CLI::App* simulate = trady::cli::add_simulate_command(app, simulate_options);
  trady::cli::ScenarioCommandOptions scenario_options;
  const trady::cli::ScenarioCommand scenario = trady::cli::add_scenario_command(app, scenario_options);
  trady::cli::VerifyCommandOptions verify_options;
  CLI::App* verify = trady::cli::add_verify_command(app, verify_options);
  trady::cli::FalsifyCommandOptions falsify_options;
  CLI::App* falsify = trady::cli::add_falsify_command(app, falsify_options);
  trady::cli::DeployCommandOptions deploy_options;
  CLI::App* deploy = trady::cli::add_deploy_command(app, deploy_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; usage mistakes exit 2 like other user errors.
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (example->parsed()) return trady::cli::run_example_command(example_options, std::cout, std::cerr);
    if (graph->parsed()) return trady::cli::run_graph_command(graph_options, std::cout);
    if (rotors.evaluate->parsed()) return trady::cli::run_rotors_evaluate(rotors_options, std::cout);
    if (rotors.optimize->parsed()) return trady::cli::run_rotors_optimize(rotors_options, std::cout, std::cerr);
    if (experiment.circle->parsed()) return trady::cli::run_experiment_circle(experiment_options, std::cout, std::cerr);
    if (experiment.yaw->parsed()) return trady::cli::run_experiment_yaw(experiment_options, std::cout, std::cerr);
    if (experiment.transition->parsed()) {
      return trady::cli::run_experiment_transition(experiment_options, std::cout, std::cerr);
    }
    if (reproduce->parsed()) return trady::cli::run_reproduce(reproduce_options, std::cout, std::cerr);
    if (simulate->parsed()) return trady::cli::run_simulate_command(simulate_options, std::cout, std::cerr);
    if (scenario.show->parsed()) return trady::cli::run_scenario_show(std::cout);
    if (scenario.check->parsed()) return trady::cli::run_scenario_check(scenario_options, std::cout);
    if (verify->parsed()) return trady::cli::run_verify_command(verify_options, std::cout, std::cerr);
    if (falsify->parsed()) return trady::cli::run_falsify_command(falsify_options, std::cout);
    if (deploy->parsed()) return trady::cli::run_deploy_command(deploy_options, std::cout, std::cerr);
  } catch (const std::invalid_argument& e) {
    std::cerr << "trady: error: " << e.what() << '\n';
    return 2;
  } catch (const std::out_of_range& e) {
    std::cerr << "trady: error: " << e.what() << '\n';
    return 2;
  } catch (const std::runtime_error& e) {
    std::cerr << "trady: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "trady: internal error: " << e.what() << '\n';
    return 70;
  }
  std::cerr << "trady: error: no command given; run trady --help\n";
  return 2;
}
