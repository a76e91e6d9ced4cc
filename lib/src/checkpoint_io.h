// The checkpoint's fields, written and read by one description: a function
// template over IO emits each field through WriteIO and fills it through
// ReadIO, so save -> load -> save is byte-identical. Internal to the
// library (checkpoint.cpp and the agents' state in agent_table.h).
#pragma once

#include <cstdint>

#include "bytes.h"
#include "nasdqn/arch.h"
#include "nasdqn/trainer.h"

namespace nasdqn {

struct WriteIO {
  ByteWriter w;
  void u8(std::uint8_t& v) { w.u8(v); }
  void u16(std::uint16_t& v) { w.u16(v); }
  void u32(std::uint32_t& v) { w.u32(v); }
  void u64(std::uint64_t& v) { w.u64(v); }
  void f32(float& v) { w.f32(v); }
  void boolean(bool& v) { w.boolean(v); }
  void fail() {}
};

struct ReadIO {
  ByteReader r;
  void u8(std::uint8_t& v) { v = r.u8(); }
  void u16(std::uint16_t& v) { v = r.u16(); }
  void u32(std::uint32_t& v) { v = r.u32(); }
  void u64(std::uint64_t& v) { v = r.u64(); }
  void f32(float& v) { v = r.f32(); }
  void boolean(bool& v) { v = r.boolean(); }
  void fail() { r.failed = true; }
};

template <typename E, typename IO>
void io_enum(IO& io, E& e) {
  std::uint8_t v = static_cast<std::uint8_t>(e);
  io.u8(v);
  e = static_cast<E>(v);
}

template <typename IO>
void io_arch(IO& io, ArchConfig& a) {
  io.u16(a.layers);
  io.u16(a.units);
  io_enum(io, a.activation);
}

// A part of a trainer's state described once by Describe<IO>, written and
// read through it (an agent's state: agent_table.h).
template <void (*Describe)(WriteIO&, Trainer&)>
void write_described(const Trainer& t, ByteWriter& w) {
  WriteIO io{w};
  Describe(io, const_cast<Trainer&>(t));  // WriteIO only reads through the references
  w = io.w;
}

template <void (*Describe)(ReadIO&, Trainer&)>
void read_described(Trainer& t, ByteReader& r) {
  ReadIO io{r};
  Describe(io, t);
  r = io.r;
}

}  // namespace nasdqn
