#pragma once
// Ctrl-C for long renders: the first SIGINT or SIGTERM asks the work to stop (it then writes
// what it has); a second one ends the program at once.

namespace radiant {

void install_interrupt_handlers();
bool interrupt_requested();
void request_interrupt();  // what the handler does; also for tests
void clear_interrupt();

}  // namespace radiant
