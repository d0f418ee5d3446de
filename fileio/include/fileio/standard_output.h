#pragma once
// Standard output is an output too: `gmr27 disasm t.gmr > listing` on a full disk must not exit 0
// with half a listing. The check runs at exit, when everything has been written.
namespace fileio {

// Registers, once, a handler that runs when the program exits: it flushes std::cout and stdout
// and closes stdout, and when any write to it failed prints "<prefix>cannot write standard
// output: <why>" on standard error and ends the program with exit code 1 (the environment
// failed), whatever code it was going to return.
void checkStandardOutputAtExit(const char* prefix);

}  // namespace fileio
