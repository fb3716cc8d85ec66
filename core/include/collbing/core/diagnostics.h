// Forwarding header: Diagnostics live in the vocabulary library (collbing/base/diagnostics.h).
#pragma once

#include "collbing/base/diagnostics.h"

namespace collbing::core {
using base::Diagnostic;
using base::Diagnostics;
using base::lineOfOffset;
}  // namespace collbing::core
