#pragma once
// Progress reporting and cancellation shared by every long-running core function. The core never prints:
// front ends pass a callback (the CLI prints percentages, the GUI moves a progress bar).
#include <atomic>
#include <functional>
#include <string_view>

#include "core/error.h"
#include "core/stage.h"

namespace fp {

/// A progress sink plus a cancel flag. Default-constructed, it reports nowhere and never cancels.
struct Progress {
    /// Called with the stage name and the fraction of that stage done, in [0, 1]. May be empty.
    std::function<void(std::string_view stage, double fraction)> on_progress;
    /// When set and true, the next report() throws CancelledError. Owned by the caller.
    const std::atomic<bool>* cancel = nullptr;

    /// Reports progress of a stage. Throws CancelledError if cancellation was requested.
    void report(std::string_view stage, double fraction) const
    {
        if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) throw CancelledError{};
        if (on_progress) on_progress(stage, fraction);
    }

    /// Reports progress of a pipeline stage under its stageName(). Throws CancelledError if cancellation was requested.
    void report(Stage stage, double fraction) const { report(stageName(stage), fraction); }

    /// Tells the sink how far a pipeline stage is without checking for cancellation: for the calling thread inside a
    /// parallel loop, whose body must not throw (it checks cancelled(); a report() after the loop throws).
    void tell(Stage stage, double fraction) const
    {
        if (on_progress) on_progress(stageName(stage), fraction);
    }

    /// True when cancellation was requested (for loops that check without reporting).
    bool cancelled() const { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }
};

}  // namespace fp
