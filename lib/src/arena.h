// A bump allocator over one caller-owned block, used only during init.
//
// The same carving code runs twice: once with base == nullptr to measure
// (trainer_footprint), once over the real block (trainer_init). Sharing the
// code is what guarantees the reported size is exactly what init takes.
#pragma once

#include <cstddef>
#include <cstdint>

namespace nasdqn {

struct Arena {
  std::uint8_t* base = nullptr;  // nullptr: measuring pass
  std::size_t capacity = 0;
  std::size_t used = 0;
};

constexpr std::size_t kArenaAlignment = 64;

constexpr std::size_t round_up(std::size_t n, std::size_t align) {
  return (n + align - 1) / align * align;
}

// Takes `count` objects of T, 64-byte aligned relative to the base (the base
// itself must be 64-byte aligned). Returns nullptr in the measuring pass.
template <typename T>
T* arena_take(Arena& arena, std::size_t count) {
  const std::size_t offset = arena.used;
  arena.used = offset + round_up(count * sizeof(T), kArenaAlignment);
  if (arena.base == nullptr) return nullptr;
  return reinterpret_cast<T*>(arena.base + offset);
}

}  // namespace nasdqn
