// MuJoCo's own messages, routed to our log: warnings to spdlog (stderr), errors to one
// "hzdhlip: failed: MuJoCo: ..." line on stderr. Nothing goes to stdout and no
// MUJOCO_LOG.TXT is written (MuJoCo writes both only when no handler is installed).
//
//   installMujocoMessageHandlers();              // once, before the first MuJoCo call
//   ...
//   for (int k = 0; k < n; ++k) mj_step(m, d);
//   throwIfSimulationReset(d);                    // SolveError when MuJoCo reset the data
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace hzdhlip {

// Sets mju_user_warning and mju_user_error. A MuJoCo error (which MuJoCo treats as fatal)
// prints one line on stderr and ends the process with exit code 1.
void installMujocoMessageHandlers();

// The last warning MuJoCo gave in this process ("" if none).
std::string lastMujocoWarning();

// MuJoCo resets mjData (time 0, the model's qpos0) when a position, velocity or acceleration
// turns NaN, Inf or huge (mjWARN_BADQPOS / BADQVEL / BADQACC), e.g. under a 1e9 N push: the
// run after that is not the scenario any more. Returns why ("" when no reset happened since
// `d` was last reset by the caller).
std::string simulationResetReason(const mjData* d);

// SolveError "MuJoCo reset the simulation: <reason>" when simulationResetReason(d) is not "".
void throwIfSimulationReset(const mjData* d);

}  // namespace hzdhlip
