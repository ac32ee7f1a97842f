#include "teleop_link.h"

namespace skate::teleop {

TeleopLink::TeleopLink(transport::Participant& participant)
    : twist_(participant), mode_(participant), controller_(participant), hal_(participant) {}

bool TeleopLink::Publish(const OperatorCommand& command) {
  bool ok = true;
  if (!mode_sent_ || command.mode != last_mode_) {
    transport::ModeRequest request;
    request.mode = command.mode;
    request.seq = ++mode_seq_;
    ok = mode_.Publish(request);
    mode_sent_ = ok;
    last_mode_ = command.mode;
  }
  ok = twist_.Publish(transport::ToTwist(command)) && ok;
  if (ok) ++published_;
  return ok;
}

void TeleopLink::PollStatus(RobotStatus* status) {
  if (controller_.TakeLatest(&status->controller)) status->have_controller = true;
  if (hal_.TakeLatest(&status->hal)) status->have_hal = true;
}

}  // namespace skate::teleop
