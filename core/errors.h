// The exceptions auxmesh throws. The command line turns each into one line on stderr and a
// non-zero exit code; library code never calls exit() or abort().
#pragma once

#include <stdexcept>
#include <string>

namespace auxmesh {

// Base class: the message is complete and meant for the user ("file.obj: face 12 ...").
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The input (file contents or options) is not acceptable.
struct InvalidInputError : Error {
  using Error::Error;
};
// A file could not be read or written.
struct IOError : Error {
  using Error::Error;
};
// A mesh has a topology the operation cannot handle, or an algorithm produced an invalid one.
struct TopologyError : Error {
  using Error::Error;
};

}  // namespace auxmesh
