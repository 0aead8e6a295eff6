#pragma once
// The shape every protocol of a run has (the study's pour, a free run). A protocol is what the
// run does to the world and what it measures; its run folder (dem/io: pour_run, free_run) drives
// it through the same stages and writes what it reports, so a new protocol is one class here and
// its folder writer, not a new loop:
//   prepare(world)        make the world ready for its first step, whether fresh or loaded
//                         from a checkpoint (after load);
//   advance(world, stop)  run to the next point where the run may be looked at, checkpointed or
//                         stopped, and return what happened there: a measurement when one was
//                         made (a batch's record for the pour);
//   done()                nothing is left to do for this scene;
//   save(out), load(in)   the protocol's own position, for a checkpoint (the world saves its own).
#include <atomic>
#include <concepts>

#include "common/binary_io.hpp"
#include "dem/world.hpp"

namespace hscell::dem {

template <class P>
concept RunProtocol = requires(P p, const P& cp, World& w, const std::atomic<bool>& stop, BinaryWriter& out, BinaryReader& in) {
  p.prepare(w);
  p.advance(w, stop);
  { cp.done() } -> std::convertible_to<bool>;
  cp.save(out);
  p.load(in);
};

}  // namespace hscell::dem
