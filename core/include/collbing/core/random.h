// Forwarding header: Rng lives in the vocabulary library (collbing/base/random.h).
#pragma once

#include "collbing/base/random.h"

namespace collbing::core {
using base::Rng;
}  // namespace collbing::core
