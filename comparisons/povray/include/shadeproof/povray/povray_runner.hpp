// The runner below render(): hand-written SDL in, image out. Used by render() and by the
// tests that verify POV-Ray's formulas with scenes written by hand.
#pragma once

#include "shadeproof/povray/povray_backend.hpp"

#include <string>
#include <vector>

namespace shadeproof::povray {

enum class OutputFormat { png16, exr };

// The argument vector for one render (argv[0] = options.executable), all settings explicit
// so Debian's povray.ini (800×600, display on, 8-bit PNG) does not apply:
//   -D -A -V -GD -GR -GS +W<w> +H<h> +FN16|+FE File_Gamma=1.0 Output_Alpha=on
//   +Iscene.pov +Oout.png|out.exr
// (-GD -GR -GS, not -GA: -GA also silences the "File '…' line N: Parse Error" message.)
// File names are relative: povray runs inside the temporary directory, which POV-Ray's I/O
// restrictions (Debian's povray.conf: read+write in the current directory) allow.
std::vector<std::string> povray_arguments(const Options& options, int width, int height,
                                          OutputFormat format);

// Writes `sdl` to scene.pov in a fresh temporary directory (mkdtemp under $TMPDIR or /tmp),
// runs povray there (fork/exec, no shell, own process group, stdout and stderr to files),
// kills the group at the time limit, reads the image, removes the directory in every case.
// Throws as render() does.
model::Image run_sdl(const std::string& sdl, int width, int height, OutputFormat format,
                     const Options& options, Log* log = nullptr);

}  // namespace shadeproof::povray
