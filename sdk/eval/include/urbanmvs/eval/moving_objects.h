// Ground-truth pixels on moving objects, from the LiDAR alone: a frame's scan point is on a moving
// object when the scans of neighbouring frames, moved into the frame with the poses, see through
// it: at its pixel they have a point clearly farther and none at its depth. A static surface is
// seen again by the neighbours (or hidden from them, which leaves its pixel empty, not farther);
// a car that drove on leaves the background visible where it was. Scores are reported on the
// moving and the static pixels apart (a moving car cannot be reconstructed from other instants).
#pragma once

#include <string>

#include "urbanmvs/core/image.h"
#include "urbanmvs/core/sequence.h"

namespace urbanmvs::eval {

struct MovingObjectOptions {
  int frame_offset = 3;            // the neighbours i - offset and i + offset, >= 1
  int window = 5;                  // pixels at fx ~721 (scaled with the focal length), odd, >= 1
  double agree_relative = 0.05;    // a neighbour point within this relative depth: seen again, > 0
  double through_relative = 0.15;  // a neighbour point farther by more than this: seen through,
                                   // > agree_relative

  bool Check(std::string* error) const;
};

// 1 where frame `frame`'s ground-truth pixel (gt > 0) lies on a moving object, else 0; same size
// as gt. Throws InputError if the sequence has no scans.
ImageU8 MovingObjectMask(const Sequence& sequence, int frame, const ImageF& gt,
                         const MovingObjectOptions& options = {});

}  // namespace urbanmvs::eval
