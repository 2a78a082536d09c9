#pragma once
// The files a user hands the programs to read (scenario files, Ipopt options files, run
// logs) must be regular files: a FIFO blocks its reader until a writer comes (the program
// hung before its run), a device such as /dev/zero never ends, a directory is no file.
#include <string>

namespace wmr {

// Why `path` is not a regular file ("... is a FIFO (a named pipe), not a file"), or empty
// when it is one or does not exist (opening it then says so).
std::string notARegularFile(const std::string& path);

}  // namespace wmr
