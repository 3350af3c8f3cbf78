#include "swarm/dds/entities.hpp"

#include <cstdlib>
#include <utility>

namespace swarm::dds {

Participant::Participant(uint32_t domain_id, bool allow_default_config) : domain_id_(domain_id) {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (!allow_default_config && (uri == nullptr || *uri == '\0')) {
    throw DdsError(
        "CYCLONEDDS_URI is not set: refusing to start Cyclone DDS unconfigured (it would use a "
        "non-loopback interface). Use deploy/cyclonedds/local.xml, e.g. "
        "CYCLONEDDS_URI=file://$PWD/deploy/cyclonedds/local.xml",
        DDS_RETCODE_PRECONDITION_NOT_MET);
  }
  handle_ = check(dds_create_participant(domain_id, nullptr, nullptr),
                  "create participant on domain " + std::to_string(domain_id));
}

Participant::~Participant() {
  if (handle_ > 0) dds_delete(handle_);
}

Participant::Participant(Participant&& other) noexcept
    : handle_(std::exchange(other.handle_, 0)), domain_id_(other.domain_id_) {}

Participant& Participant::operator=(Participant&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = std::exchange(other.handle_, 0);
    domain_id_ = other.domain_id_;
  }
  return *this;
}

GuardCondition::GuardCondition(const Participant& participant)
    : handle_(check(dds_create_guardcondition(participant.handle()), "create guard condition")) {}

void GuardCondition::trigger() const { dds_set_guardcondition(handle_, true); }
void GuardCondition::reset() const { dds_set_guardcondition(handle_, false); }
bool GuardCondition::triggered() const {
  bool t = false;
  dds_read_guardcondition(handle_, &t);
  return t;
}

WaitSet::WaitSet(const Participant& participant)
    : handle_(check(dds_create_waitset(participant.handle()), "create waitset")) {}

void WaitSet::attach_entity(dds_entity_t entity) {
  check(dds_waitset_attach(handle_, entity, static_cast<dds_attach_t>(entity)), "attach to waitset");
}

int WaitSet::wait(std::chrono::nanoseconds timeout) const {
  const dds_duration_t t = timeout.count() < 0 ? 0 : static_cast<dds_duration_t>(timeout.count());
  return dds_waitset_wait(handle_, nullptr, 0, t);
}

}  // namespace swarm::dds
