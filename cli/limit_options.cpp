#include "limit_options.h"

#include <charconv>

#include "vamir/error.h"

namespace vamir::cli {

void add_seed_option(CLI::App* command, std::uint64_t& seed, const std::string& description) {
  command
      ->add_option_function<std::string>(
          "--seed",
          [&seed](const std::string& text) {
            std::uint64_t value = 0;
            const auto [end, error] =
                std::from_chars(text.data(), text.data() + text.size(), value);
            if (text.empty() || error != std::errc() || end != text.data() + text.size())
              throw UsageError("--seed " + text +
                               ": expected an integer from 0 to 18446744073709551615");
            seed = value;
          },
          description + " (an integer from 0 to 2^64 - 1; default " + std::to_string(seed) + ")")
      ->type_name("UINT64");
}

void add_memory_option(CLI::App* command, MemoryLimit& limit) {
  command
      ->add_option_function<std::string>(
          "--max-memory",
          [&limit](const std::string& text) { limit.bytes = parse_memory_size(text); },
          "Refuse, before allocating, a run whose estimated peak memory exceeds SIZE (4G, 512M, "
          "bytes; default: " +
              std::to_string(int(default_memory_share * 100)) + "% of the available memory)")
      ->type_name("SIZE");
}

}  // namespace vamir::cli
