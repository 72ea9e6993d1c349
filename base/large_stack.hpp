// The tree walks recurse once per nesting level of the model (the parser allows 10 000): an
// evaluation runs on a thread with a large stack, whoever calls it (the CLI's main thread, a
// Python interpreter's).
#pragma once

#include <functional>

namespace csgeval {

// Runs `body` on a thread with a 512 MiB stack and waits for it; what it throws is rethrown here.
// Runs it on the calling thread when no thread can be made.
void run_with_large_stack(const std::function<void()>& body);

}  // namespace csgeval
