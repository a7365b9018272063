// A catalogue of realistic porting bugs, as data: each has a name, what a port gets wrong and, where
// that is natural, a CPU emulation (tests/port_emulation.h): the reference renderer with the one
// stage the bug touches perturbed. tests/port_tier_test.cpp checks that every one fails the port
// tier on at least one image of the golden set, and reports by how much.
#pragma once

#include <string>
#include <vector>

#include "port_emulation.h"

namespace folar::test {

struct PortingBug {
  const char* name;
  const char* description;
  EmulatedPort port;  // the reference with the bug
};

// Every bug of the catalogue with its CPU emulation.
const std::vector<PortingBug>& portingBugs();

// The fragment stage as the catalogue rewrites it, with no bug: it must give the reference's bits.
ShadeFunction rewrittenReferenceShade();

}  // namespace folar::test
