#include <ice_impact/utilities/warnings.h>

#include <iostream>
#include <mutex>

namespace IceImpact
{
  namespace
  {
    WarningSink &
    sink()
    {
      static WarningSink current = [](const std::string &message) {
        std::cerr << "Warning: " << message << std::endl;
      };
      return current;
    }

    std::mutex &
    sink_mutex()
    {
      static std::mutex mutex;
      return mutex;
    }
  } // namespace

  void
  warn(const std::string &message)
  {
    const std::lock_guard<std::mutex> lock(sink_mutex());
    sink()(message);
  }

  WarningSink
  set_warning_sink(const WarningSink &new_sink)
  {
    const std::lock_guard<std::mutex> lock(sink_mutex());
    WarningSink                       previous = sink();
    sink()                                     = new_sink;
    return previous;
  }
} // namespace IceImpact
