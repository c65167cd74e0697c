#pragma once
// Sub-commands that live in their own files. Each gets the arguments after its name and returns the exit status
// (app/exit_status.hpp); it may throw, and main() reports the exception with the matching status.
namespace trackdyn::app {

/// `trackdyn sweep CASE [-o DIR] [--jobs N]` (SPEC §5).
int cmd_sweep(int argc, char** argv);

/// `trackdyn receptance CASE --x X [--rail R] [--f 20:2000:1] [-o OUT.h5]` (SPEC §5).
int cmd_receptance(int argc, char** argv);

}  // namespace trackdyn::app
