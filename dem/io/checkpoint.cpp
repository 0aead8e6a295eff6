#include "dem/io/checkpoint.hpp"

#include <functional>

#include "common/atomic_file.hpp"
#include "common/binary_io.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "dem/io/scene_toml.hpp"

namespace hscell::dem {
namespace {

constexpr char kMagic[8] = {'H', 'S', 'C', 'E', 'L', 'L', 'C', 'K'};
// 2: the protocol's tag after the scene hash, the World before the protocol's part.
// 3: the World's sleep state after the integrator's.
constexpr std::uint32_t kVersion = 3;
enum class Kind : std::uint32_t { pour = 1, free = 2 };

std::uint64_t scene_hash(const Scene& s) {
  const std::string text = scene_to_toml(s);
  return fnv1a64(text.data(), text.size());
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
                   const std::function<void(BinaryReader&)>& protocol_part) {
  const std::string bytes = read_input_file(path, "checkpoint");
  const std::string where = path.string();
  BinaryReader head(bytes, where);
  char magic[8];
  for (char& c : magic) c = head.pod<char>();
  if (std::string(magic, 8) != std::string(kMagic, 8)) throw_input_error(where, "not an hscell checkpoint");
  const auto version = head.pod<std::uint32_t>();
  if (version != kVersion)
    throw_input_error(where, "checkpoint version " + std::to_string(version) + ", this hscell reads version " +
                                 std::to_string(kVersion));
  const auto size = head.pod<std::uint64_t>();
  const auto sum = head.pod<std::uint64_t>();
  const std::size_t header = sizeof(kMagic) + sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t);
  if (bytes.size() - header != size) throw_input_error(where, "truncated checkpoint");
  const std::string body_bytes = bytes.substr(header);
  if (fnv1a64(body_bytes.data(), body_bytes.size()) != sum) throw_input_error(where, "checkpoint is damaged (checksum)");
  BinaryReader body(body_bytes, where);
  if (body.pod<std::uint64_t>() != scene_hash(s))
    throw_input_error(where, "checkpoint was written for another scene than " + (path.parent_path() / "scene.toml").string());
  if (body.pod<Kind>() != kind) throw_input_error(where, "checkpoint was written by another protocol");
  w.load(body);
  protocol_part(body);
  if (!body.at_end()) throw_input_error(where, "checkpoint has trailing data");
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Scene& s, const World& w, const PourProtocol& pour,
                      const CheckpointProgress& progress) {
  write_envelope(path, s, w, Kind::pour, [&](BinaryWriter& out) {
    out.pod<std::uint64_t>(progress.batch_rows);
    out.pod(progress.last.has_value());
    out.pod(progress.last.value_or(BatchRecord{}));
    pour.save(out);
  });
}

CheckpointProgress read_checkpoint(const std::filesystem::path& path, const Scene& s, World& w, PourProtocol& pour) {
  CheckpointProgress p;
  read_envelope(path, s, w, Kind::pour, [&](BinaryReader& in) {
    p.batch_rows = in.pod<std::uint64_t>();
    const bool has_last = in.pod<bool>();
    const BatchRecord last = in.pod<BatchRecord>();
    if (has_last) p.last = last;
    pour.load(in);
  });
  return p;
}

void write_checkpoint(const std::filesystem::path& path, const Scene& s, const World& w, const FreeRunProgress& progress) {
  write_envelope(path, s, w, Kind::free, [&](BinaryWriter& out) { out.pod(progress); });
}

FreeRunProgress read_checkpoint(const std::filesystem::path& path, const Scene& s, World& w) {
  FreeRunProgress p;
  read_envelope(path, s, w, Kind::free, [&](BinaryReader& in) { in.pod(p); });
  return p;
}

}  // namespace hscell::dem
