#include "dem/kept_contacts.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace hscell::dem {

void KeptContacts::put(std::size_t s, const KeptContact& c) {
  pair[s] = c.pair, owner[s] = c.owner, partner[s] = c.partner;
  ri[s] = c.ri, rj[s] = c.rj, meff[s] = c.meff;
  ux[s] = c.u.x, uy[s] = c.u.y, uz[s] = c.u.z;
}

void KeptContacts::lay_out(const std::vector<KeptContact>& contacts, std::uint32_t k_begin, std::uint32_t k_end,
                           std::size_t thread, const CodeIndex& index) {
  const std::size_t nb = std::max<std::size_t>(1, (contacts.size() + kFill - 1) / kFill), slots = nb * kBlock;
  if (slots >= kSlotMask) throw std::length_error("too many contacts for one thread's list");
  for (auto* a : {&pair, &owner, &partner}) a->assign(slots, 0);
  for (auto* a : {&ri, &rj, &meff, &ux, &uy, &uz}) a->assign(slots, 0.0);
  out.assign(slots + 1, PairOutput{});
  used.assign(nb, 0);
  first_pair.assign(nb + 1, k_end);
  first_pair[0] = k_begin;
  for (std::size_t q = 0; q < contacts.size(); ++q) {
    const std::size_t b = q / kFill, s = b * kBlock + q % kFill;
    if (q % kFill == 0 && b > 0) first_pair[b] = contacts[q].pair;
    put(s, contacts[q]);
    ++used[b];
    index.set(contacts[q].pair, contacts[q].partner, output_code(thread, s));
  }
}

void KeptContacts::edit(const std::uint32_t* now, std::size_t count, const ContactSource& src, std::size_t thread,
                        const CodeIndex& index) {
  // The contacts of block b's pairs, merged with those it holds.
  auto merge = [&](std::size_t s0, std::size_t u, std::size_t c, std::size_t e) {
    const std::uint32_t* old = pair.data() + s0;
    std::size_t a = 0;
    for (std::size_t q = c; q < e; ++q) {
      for (; a < u && old[a] < now[q]; ++a) index.set(old[a], partner[s0 + a], 0);  // ended
      if (a < u && old[a] == now[q]) merged.push_back(at(s0 + a++));
      else merged.push_back(src.contact(now[q], {}));
    }
    for (; a < u; ++a) index.set(old[a], partner[s0 + a], 0);
  };
  std::size_t c = 0;
  for (std::size_t b = 0; b < blocks(); ++b) {
    const std::size_t s0 = b * kBlock, u = used[b];
    const std::uint32_t k_end = first_pair[b + 1];
    // Most blocks hold the same contacts as the step before.
    if (c + u <= count && (c + u == count || now[c + u] >= k_end) &&
        (u == 0 || std::memcmp(pair.data() + s0, now + c, u * sizeof(std::uint32_t)) == 0)) {
      c += u;
      continue;
    }
    std::size_t e = c;
    while (e < count && now[e] < k_end) ++e;
    if (e - c > kBlock) {
      // No room: every block merged into one run, laid out anew.
      merged.clear();
      std::size_t q = 0;
      for (std::size_t d = 0; d < blocks(); ++d) {
        std::size_t r = q;
        while (r < count && now[r] < first_pair[d + 1]) ++r;
        merge(d * kBlock, used[d], q, r);
        q = r;
      }
      const std::uint32_t k_begin = first_pair[0], k_last = first_pair[blocks()];
      const std::vector<KeptContact> all = std::move(merged);
      merged.clear();
      return lay_out(all, k_begin, k_last, thread, index);
    }
    merged.clear();
    merge(s0, u, c, e);
    for (std::size_t m = 0; m < merged.size(); ++m) {
      put(s0 + m, merged[m]);
      index.set(merged[m].pair, merged[m].partner, output_code(thread, s0 + m));
    }
    used[b] = static_cast<std::uint32_t>(merged.size());
    c = e;
  }
}

void KeptContacts::scatter(Vec3* history, std::uint8_t* touch, Vec3* force, Vec3* torque) const {
  for (std::size_t b = 0; b < blocks(); ++b)
    for (std::size_t s = b * kBlock, e = s + used[b]; s < e; ++s) {
      const std::uint32_t k = pair[s];
      touch[k] = 1;
      history[k] = {ux[s], uy[s], uz[s]};
      force[k] = out[s + 1].force;
      torque[k] = out[s + 1].torque;
    }
}

}  // namespace hscell::dem
