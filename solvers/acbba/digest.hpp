#pragma once
// Digest heartbeats (docs/acbba.md "Digest heartbeats"): anti-entropy as in
// Demers et al., "Epidemic algorithms for replicated database maintenance"
// (PODC 1987), with one summary per block of tasks instead of the entries.
// A heartbeat carries one 64-bit hash per block of kDigestBlock tasks; a
// receiver whose block hash differs answers the sender with the block's
// entries (runner.cpp).

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

#include "solvers/acbba/decide.hpp"

namespace teamtask::acbba {

/// Tasks per digest block: task j is in block j / kDigestBlock.
inline constexpr int kDigestBlock = 64;

/// Number of digest blocks of `num_tasks` tasks.
inline std::size_t digest_blocks(int num_tasks) {
  return (static_cast<std::size_t>(num_tasks) + kDigestBlock - 1) / kDigestBlock;
}

/// Is the entry touched (a winner, or a stamp > 0)? Untouched entries say
/// nothing a receiver does not assume; heartbeats and digests leave them out.
inline bool touched(const Entry& e) { return e.winner != kNone || e.time > 0.0; }

/// The splitmix64 finaliser (Steele, Lea & Flood 2014): a bijection on
/// 64-bit words whose output bits each depend on every input bit.
inline std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBULL;
  x ^= x >> 31;
  return x;
}

/// The digest of one block: a hash chained over its touched entries, in
/// task order, of (task, winner, bid bits, stamp bits); `first` is the task
/// of block[0]. Equal blocks give equal digests; different ones collide with
/// probability about 2^-64 (docs/acbba.md "Digest heartbeats": a collision
/// only delays a repair).
inline std::uint64_t block_digest(std::span<const Entry> block, int first) {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (std::size_t n = 0; n < block.size(); ++n) {
    const Entry& e = block[n];
    if (!touched(e)) continue;
    const auto task = static_cast<std::uint32_t>(first + static_cast<int>(n));
    const auto winner = static_cast<std::uint32_t>(e.winner);
    h = mix64(h ^ ((static_cast<std::uint64_t>(task) << 32) | winner));
    h = mix64(h ^ std::bit_cast<std::uint64_t>(e.bid));
    h = mix64(h ^ std::bit_cast<std::uint64_t>(e.time));
  }
  return h;
}

/// Size model of a digest heartbeat of `blocks` blocks: the 16-byte header
/// of every ACBBA message + 8 bytes per block (docs/acbba.md "Messages").
inline long long digest_bytes(std::size_t blocks) { return 16 + 8 * static_cast<long long>(blocks); }

}  // namespace teamtask::acbba
