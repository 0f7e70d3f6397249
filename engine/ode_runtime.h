#pragma once
// Process- and thread-level ODE set-up that every Simulation relies on.

namespace fg {

/// Initialises ODE once per process and routes its messages to a per-thread counter. An ODE
/// error or failed internal assertion prints one line and exits with status 2: ODE aborts the
/// process if its handler returns, and it cannot be unwound (its destructors assert again).
void ensure_ode_initialized();

/// Allocates ODE's per-thread data for the calling thread (once per thread).
void ensure_ode_thread_data();

/// Number of ODE messages (solver warnings) raised on the calling thread so far.
int ode_messages_on_this_thread();

}  // namespace fg
