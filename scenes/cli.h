// scenes/cli.h — the ffraster command line as a function: the program's main() calls it with
// std::cout and std::cerr, the tests with string streams.
//   ffraster render [SCENE.json] -o OUT.png [--size WxH] [--threads N] [--trace-pixel X,Y]
//                   [--frames N] [--frame-range A:B] [--limit NAME=VALUE]...
//   ffraster figures -o DIR [--threads N]
//   ffraster quality -o DIR [--size N] [--threads N]
//   ffraster normalmap HEIGHT.png -o NORMALS.png [--strength S] [--gradient G] [--edges E]
//   ffraster texture NAME -o OUT.png [--size N|WxH] [--face F] ...   (a built-in generated texture)
//   ffraster --help | --version
// Returns the exit status: 0 success; 2 bad input or usage (one message on `err` naming the
// file and the place); 1 internal failure. Outputs are written atomically, only on success.
#pragma once

#include <iosfwd>

namespace ffr {

int run_cli(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace ffr
