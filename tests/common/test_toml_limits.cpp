#include "common/toml_limits.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/input_error.hpp"

using hscell::check_toml_limits;
using hscell::InputError;
using hscell::kMaxTomlDepth;

namespace {

std::string dotted_key(std::size_t parts) {
  std::string k = "a";
  for (std::size_t i = 1; i < parts; ++i) k += ".a";
  return k;
}

std::string message_of(const std::string& text) {
  try {
    check_toml_limits(text, "x.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TomlLimits, OrdinaryFilesPass) {
  const std::string scene =
      "# a scene\nprotocol = \"pour\"\n[cell]\nw = 6.0 # 1.2.3.4\nlength = 60.0\n[pour]\ngrains = 2000\n"
      "[[particle]]\nx = [1.5, 2.5, 3.5]\n[output]\ntrajectory_ids = [1, 2, 3]\n"
      "s = \"a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z.a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s.t.u.v.w.x.y.z.a.b.c\"\n"
      "m = '''\n[[[[[[\n'''\nt = {a.b = 1, c = [1.0, 2.0, {d.e = 3}]}\n\"wall.mu\" = [0.1, 0.2]\n";
  EXPECT_EQ(message_of(scene), "");
  EXPECT_EQ(message_of(dotted_key(kMaxTomlDepth) + " = 1\n"), "");
}

TEST(TomlLimits, DeepDottedKeysAreRefusedWithTheLine) {
  EXPECT_NE(message_of("x = 1\n" + dotted_key(kMaxTomlDepth + 1) + " = 1\n").find("x.toml:2: tables nested 65 deep"),
            std::string::npos);
  // The shape that crashed toml++ (exit 139): tens of thousands of components.
  EXPECT_NE(message_of(dotted_key(50000) + " = 1\n").find("x.toml:1"), std::string::npos);
  EXPECT_NE(message_of("[" + dotted_key(50000) + "]\n").find("x.toml:1"), std::string::npos);
  EXPECT_NE(message_of("[" + dotted_key(40) + "]\n" + dotted_key(40) + " = 1\n").find("x.toml:2"), std::string::npos);
}

TEST(TomlLimits, DeepInlineTablesAndArraysAreRefused) {
  std::string inline_tables = "v = ";
  for (int i = 0; i < 30; ++i) inline_tables += "{" + dotted_key(3) + " = ";
  inline_tables += "1" + std::string(30, '}') + "\n";
  EXPECT_NE(message_of(inline_tables).find("tables nested"), std::string::npos);
  EXPECT_NE(message_of("v = " + std::string(100, '[') + std::string(100, ']') + "\n").find("tables nested"), std::string::npos);
}

TEST(TomlLimits, HugeTextIsRefusedBySize) {
  const std::string big(hscell::kMaxTomlBytes + 1, '#');
  EXPECT_NE(message_of(big).find("more than the 64 MiB"), std::string::npos);
}
