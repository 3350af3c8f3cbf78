#include "swarm/agent/flight_params.hpp"

namespace swarm::agent {

void AgentFlightParams::load(const ConfigNode& node) {
  if (auto c = node.optional_child("controller")) controller.load(*c);
  if (auto c = node.optional_child("time_allocation")) time_allocation.load(*c);
  if (auto c = node.optional_child("formation_frame")) formation_frame.load(*c);
  if (auto c = node.optional_child("estimator")) estimator.load(*c);
  node.reject_unknown_keys();
  validate();
}

void AgentFlightParams::validate() const {
  controller.validate();
  time_allocation.validate();
  formation_frame.validate();
}

AgentFlightParams AgentFlightParams::load_file(const std::string& path) {
  AgentFlightParams params;
  params.load(ConfigNode::load_file(path));
  return params;
}

}  // namespace swarm::agent
