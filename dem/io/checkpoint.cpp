#include "dem/io/checkpoint.hpp"

#include <cstddef>
#include <cstring>
#include <functional>
#include <iostream>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/binary_io.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "dem/io/scene_toml.hpp"

namespace hscell::dem {
namespace {

constexpr char kMagic[8] = {'H', 'S', 'C', 'E', 'L', 'L', 'C', 'K'};
// 2: the protocol's tag after the scene hash, the World before the protocol's part.
// 3: the World's sleep state after the integrator's; BatchRecord::asleep.
// 4: BatchRecord::line and stresses_fit (the fitted surface line).
//    and a pour's digest of the batches.csv rows it covers, after the protocol's part.
// 5: the World's rebuild rule (run.flight_group) after its counters.
constexpr std::uint32_t kVersion = 5;
// Still read: a run started before sleeping grains existed goes on with a newer hscell.
constexpr std::uint32_t kOldestReadable = 2;
enum class Kind : std::uint32_t { pour = 1, free = 2 };

// Whether `hash` names this scene: as this hscell writes it, or as the folder's scene.toml
// holds it - written, every key resolved, by the hscell that started the run, which may have
// known fewer keys (the ones added since take their defaults, which keep the old behaviour).
bool made_for(std::uint64_t hash, const Scene& s, const std::filesystem::path& dir) {
  if (hash == scene_hash(s)) return true;
  std::error_code ec;
  if (!std::filesystem::exists(dir / "scene.toml", ec)) return false;
  const std::string text = read_input_file(dir / "scene.toml", "scene");
  return hash == fnv1a64(text.data(), text.size());
}

void write_envelope(const std::filesystem::path& path, const Scene& s, const World& w, Kind kind,
                    const std::function<void(BinaryWriter&)>& protocol_part) {
  BinaryWriter body;
  body.pod(scene_hash(s));
  body.pod(kind);
  w.save(body);
  protocol_part(body);
  BinaryWriter head;
  head.pod(kMagic);
  head.pod(kVersion);
  head.pod<std::uint64_t>(body.bytes().size());
  head.pod(fnv1a64(body.bytes().data(), body.bytes().size()));
  write_file_atomic(path, head.bytes() + body.bytes());
}

void read_envelope(const std::filesystem::path& path, const Scene& s, World& w, Kind kind,
                   const std::function<void(BinaryReader&, std::uint32_t version)>& protocol_part) {
  const std::string bytes = read_input_file(path, "checkpoint");
  const std::string where = path.string();
  BinaryReader head(bytes, where);
  char magic[8];
  for (char& c : magic) c = head.pod<char>();
  if (std::string(magic, 8) != std::string(kMagic, 8)) throw_input_error(where, "not an hscell checkpoint");
  const auto version = head.pod<std::uint32_t>();
  if (version < kOldestReadable || version > kVersion)
    throw_input_error(where, "checkpoint version " + std::to_string(version) + ", this hscell reads versions " +
                                 std::to_string(kOldestReadable) + " to " + std::to_string(kVersion));
  const auto size = head.pod<std::uint64_t>();
  const auto sum = head.pod<std::uint64_t>();
  const std::size_t header = sizeof(kMagic) + sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t);
  if (bytes.size() - header != size) throw_input_error(where, "truncated checkpoint");
  const std::string body_bytes = bytes.substr(header);
  if (fnv1a64(body_bytes.data(), body_bytes.size()) != sum) throw_input_error(where, "checkpoint is damaged (checksum)");
  BinaryReader body(body_bytes, where);
  if (!made_for(body.pod<std::uint64_t>(), s, path.parent_path()))
    throw_input_error(where, "checkpoint was written for another scene than " + (path.parent_path() / "scene.toml").string());
  if (body.pod<Kind>() != kind) throw_input_error(where, "checkpoint was written by another protocol");
  w.load(body, version >= 3, version >= 5);
  if (w.config().flight_group != s.run.flight_group)
    std::cerr << "hscell: " << where << ": this run began with run.flight_group = "
              << (w.config().flight_group ? "true" : "false") << " and goes on so\n";
  protocol_part(body, version);
  if (!body.at_end()) throw_input_error(where, "checkpoint has trailing data");
}

// Older versions' BatchRecord is a prefix of today's: version 2 ended before `asleep` (nothing
// slept then), version 3 before `line` (the fitted surface line was not measured).
BatchRecord read_batch_record(BinaryReader& in, std::uint32_t version) {
  static_assert(offsetof(BatchRecord, stresses_fit) + sizeof(BatchRecord::stresses_fit) == sizeof(BatchRecord),
                "stresses_fit is BatchRecord's last member");
  static_assert(offsetof(BatchRecord, asleep) + sizeof(BatchRecord::asleep) == offsetof(BatchRecord, line),
                "the members version 3 lacked follow `asleep`");
  if (version >= 4) return in.pod<BatchRecord>();
  BatchRecord r{};
  const std::size_t size = version >= 3 ? offsetof(BatchRecord, line) : offsetof(BatchRecord, asleep);
  std::vector<char> bytes(size);
  for (char& c : bytes) c = in.pod<char>();
  std::memcpy(static_cast<void*>(&r), bytes.data(), size);
  if (version < 3) r.asleep = 0;
  r.line = SurfaceLine{};
  r.stresses_fit = pile_stresses(r.forces, r.line.L_fit, r.line.H_fit, 1.0);
  return r;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Scene& s, const World& w, const PourProtocol& pour,
                      const CheckpointProgress& progress) {
  write_envelope(path, s, w, Kind::pour, [&](BinaryWriter& out) {
    out.pod<std::uint64_t>(progress.batch_rows);
    out.pod(progress.last.has_value());
    out.pod(progress.last.value_or(BatchRecord{}));
    pour.save(out);
    out.pod(progress.rows_digest.value_or(0));
  });
}

CheckpointProgress read_checkpoint(const std::filesystem::path& path, const Scene& s, World& w, PourProtocol& pour) {
  CheckpointProgress p;
  read_envelope(path, s, w, Kind::pour, [&](BinaryReader& in, std::uint32_t version) {
    p.batch_rows = in.pod<std::uint64_t>();
    const bool has_last = in.pod<bool>();
    const BatchRecord last = read_batch_record(in, version);
    if (has_last) p.last = last;
    pour.load(in);
    if (version >= 4) p.rows_digest = in.pod<std::uint64_t>();
  });
  return p;
}

// The protocol's limits first, then the streams' lengths: the layout of the one record that
// free-run checkpoints always had, so older ones load as they are.
void write_checkpoint(const std::filesystem::path& path, const Scene& s, const World& w, const FreeProtocol& free,
                      const FreeRunProgress& progress) {
  write_envelope(path, s, w, Kind::free, [&](BinaryWriter& out) {
    free.save(out);
    out.pod(progress);
  });
}

FreeRunProgress read_checkpoint(const std::filesystem::path& path, const Scene& s, World& w, FreeProtocol& free) {
  FreeRunProgress p;
  read_envelope(path, s, w, Kind::free, [&](BinaryReader& in, std::uint32_t) {
    free.load(in);
    in.pod(p);
  });
  return p;
}

}  // namespace hscell::dem
