#include "skate/hal/hardware_driver.h"

namespace skate::hal {

const char* ToString(ReadStatus status) {
  switch (status) {
    case ReadStatus::kOk:
      return "ok";
    case ReadStatus::kNoData:
      return "no data";
    case ReadStatus::kTimeout:
      return "timeout";
    case ReadStatus::kFault:
      return "fault";
  }
  return "?";
}

}  // namespace skate::hal
