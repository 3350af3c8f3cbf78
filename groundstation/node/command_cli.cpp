#include "command_cli.hpp"

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "swarm/common/swarm_link.hpp"
#include "swarm/dds/convert/command.hpp"
#include "swarm/dds/entities.hpp"

namespace swarm::groundstation {
namespace {

struct CommandOptions {
  std::string kind;
  unsigned mission_id = 1;
  unsigned domain_id = 0;
  double margin_s = 0.5;  // s (sim) between the newest clock sample and the effect
  double wait_s = 5.0;    // s (wall) to wait for agents to match and receive it
  unsigned seq = 1000;    // above the dispatcher's own sequence numbers
};

int send(const CommandOptions& o) {
  const std::map<std::string, MissionCommand> kinds = {{"execute", MissionCommand::kExecute},
                                                       {"abort", MissionCommand::kAbort},
                                                       {"return-home", MissionCommand::kReturnHome},
                                                       {"land", MissionCommand::kLand}};
  dds::Participant participant(o.domain_id);
  dds::Topic<swarm_msgs_Command> topic(participant);
  dds::Topic<swarm_msgs_Clock> clock_topic(participant);
  dds::Writer<swarm_msgs_Command> writer(participant, topic);
  dds::Reader<swarm_msgs_Clock> clock(participant, clock_topic, dds::SampleLimits{});
  // Wait (bounded) for the agents' readers and for the clock, so that the
  // command takes effect a margin after the current simulation time.
  double sim_time = 0.0;
  bool have_clock = false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while (std::chrono::steady_clock::now() < until &&
         (writer.matched_readers() < 1 || !have_clock)) {
    clock.take([&](const swarm_msgs_Clock& c, const dds_sample_info_t&) {
      sim_time = std::max(sim_time, c.sim_time);
      have_clock = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (writer.matched_readers() < 1) {
    std::fprintf(stderr, "error: command: no agent on domain %u within %.1f s\n", o.domain_id,
                 o.wait_s);
    return 1;
  }
  CommandSample c;
  c.mission_id = o.mission_id;
  c.command = kinds.at(o.kind);
  c.issue_time = sim_time;
  c.effective_time = sim_time + o.margin_s;
  c.seq = o.seq;
  if (const dds_return_t rc = writer.write(dds::to_msg(c)); rc < 0) {
    std::fprintf(stderr, "error: command: write failed: %s\n", dds::retcode_text(rc).c_str());
    return 1;
  }
  // Reliable delivery to the matched agents before the writer goes away
  // (transient-local data lives with its writer).
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::printf("%s sent to mission %u (%d readers), effective at t=%.2f s\n", o.kind.c_str(),
              o.mission_id, writer.matched_readers(), c.effective_time);
  return 0;
}

}  // namespace

void add_command_subcommand(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<CommandOptions>();
  CLI::App* cmd =
      app.add_subcommand("command", "Send EXECUTE, ABORT, RETURN_HOME or LAND to the swarm");
  cmd->add_option("kind", opts->kind, "execute, abort, return-home or land")
      ->required()
      ->check(CLI::IsMember({"execute", "abort", "return-home", "land"}));
  cmd->add_option("--mission-id", opts->mission_id, "Mission the command is for")
      ->capture_default_str();
  cmd->add_option("--domain-id", opts->domain_id, "DDS domain id")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  cmd->add_option("--margin", opts->margin_s,
                  "Simulated seconds between the newest clock sample and the effect")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--wait", opts->wait_s, "Wall seconds to wait for the agents")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  cmd->add_option("--seq", opts->seq, "Command sequence number (must exceed earlier ones)")
      ->capture_default_str();
  cmd->callback([opts, &exit_code] {
    try {
      exit_code = send(*opts);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: command: %s\n", e.what());
      exit_code = 1;
    }
  });
}

}  // namespace swarm::groundstation
