#include "urbanmvs/core/sequence.h"

#include <stdexcept>

namespace urbanmvs {

Frame FrameSource::RightInfo(int) const {
  throw std::logic_error("FrameSource::RightInfo: this source has no stereo partner");
}

Frame FrameSource::LoadRight(int) const {
  throw std::logic_error("FrameSource::LoadRight: this source has no stereo partner");
}

}  // namespace urbanmvs
