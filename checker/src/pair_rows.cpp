#include "pair_rows.hpp"

namespace chk {
namespace {
bool is_number(const Node& n) { return n.kind == Node::number || n.kind == Node::string; }

// A sparse row's key as its index: canonical decimal ("0", "17"), below 2^32; else nullopt.
std::optional<std::uint32_t> sparse_key(const std::string& key) {
  if (key.empty() || key.size() > 10 || (key[0] == '0' && key.size() > 1)) return std::nullopt;
  std::uint64_t v = 0;
  for (char c : key) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
  }
  if (v > UINT32_MAX) return std::nullopt;
  return static_cast<std::uint32_t>(v);
}

}  // namespace

void StreamedRewards::take(std::size_t s, Node&& row) {
  const std::size_t before = values.size();
  bool plain = row.kind == Node::array;
  for (std::size_t k = 0; plain && k < row.items.size(); ++k)
    plain = is_number(row.items[k]) && values.push_number(row.items[k].text);
  if (!plain) values.truncate(before), kept.emplace(s, std::move(row));
  end.push_back(values.size());
}

void StreamedTransitions::take(std::size_t s, Node&& block) {
  const std::size_t values_before = values.size(), rows_before = row_end.size();
  auto entry = [&](std::optional<std::uint32_t> index, const Node& v) {
    if (!index || !is_number(v) || !values.push_number(v.text)) return false;
    return col.push_back(*index), true;
  };
  bool plain = block.kind == Node::array;
  for (std::size_t a = 0; plain && a < block.items.size(); ++a) {
    const Node& row = block.items[a];
    if (row.kind == Node::array)
      for (std::size_t j = 0; plain && j < row.items.size(); ++j)
        plain = j <= UINT32_MAX && entry(static_cast<std::uint32_t>(j), row.items[j]);
    else if (row.kind == Node::object)
      for (std::size_t k = 0; plain && k < row.members.size(); ++k)
        plain = entry(sparse_key(row.members[k].key), row.members[k].value);
    else
      plain = false;
    if (plain) row_end.push_back(values.size()), dense.push_back(row.kind == Node::array);
  }
  if (!plain) {
    values.truncate(values_before), col.resize(values_before);
    row_end.resize(rows_before), dense.resize(rows_before);
    kept.emplace(s, std::move(block));
  }
  state_end.push_back(row_end.size());
}

Streams PairStreams::sinks() {
  Streams out;
  for (int side = 0; side < 2; ++side) {
    const std::string ptr = side ? "/target" : "/source";
    out[ptr + "/reward"] = [this, side](std::size_t s, Node&& n) { reward[side].take(s, std::move(n)); };
    out[ptr + "/transition"] = [this, side](std::size_t s, Node&& n) { transition[side].take(s, std::move(n)); };
  }
  return out;
}

}  // namespace chk
