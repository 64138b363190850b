#include "slam_core/messages/SlamMessage.h"

#include <array>
#include <utility>

namespace slamsim::core {
namespace {

struct KindTraits {
  const char* name;
  const char* description;
  char log_tag;
};

// Each alternative's traits, indexed by MessageKind.
template <size_t... I>
constexpr std::array<KindTraits, sizeof...(I)> traitsOf(std::index_sequence<I...>) {
  return {{{std::variant_alternative_t<I, SlamMessage>::kKindName,
            std::variant_alternative_t<I, SlamMessage>::kKindDescription,
            std::variant_alternative_t<I, SlamMessage>::kLogTag}...}};
}
constexpr auto kTraits = traitsOf(std::make_index_sequence<kMessageKindCount>());

const KindTraits& traits(MessageKind kind) { return kTraits.at(static_cast<size_t>(kind)); }

}  // namespace

const char* messageKindName(MessageKind kind) { return traits(kind).name; }

const char* messageKindDescription(MessageKind kind) { return traits(kind).description; }

char logTagOf(MessageKind kind) { return traits(kind).log_tag; }

std::optional<MessageKind> messageKindOfLogTag(char tag) {
  for (MessageKind k : allMessageKinds()) {
    if (logTagOf(k) == tag) return k;
  }
  return std::nullopt;
}

const std::vector<MessageKind>& allMessageKinds() {
  static const std::vector<MessageKind> kinds = [] {
    std::vector<MessageKind> out;
    for (int i = 0; i < kMessageKindCount; ++i) out.push_back(static_cast<MessageKind>(i));
    return out;
  }();
  return kinds;
}

double stampOf(const SlamMessage& message) {
  return std::visit([](const auto& m) { return m.stamp(); }, message);
}

std::vector<MessageKind> MessageKinds::list() const {
  std::vector<MessageKind> out;
  for (MessageKind k : allMessageKinds()) {
    if (contains(k)) out.push_back(k);
  }
  return out;
}

}  // namespace slamsim::core
