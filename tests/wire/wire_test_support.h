// Scratch directories and MCAP read-back helpers for the wire and plot tests.
#pragma once

#include "../support/mcap_read_back.h"
#include "../support/temp_dir.h"

namespace servo::wire::testing {

using test_support::read_back;
using test_support::ReadBack;
using test_support::StoredMessage;
using test_support::TempDir;

}  // namespace servo::wire::testing
