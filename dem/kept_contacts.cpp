#include "dem/kept_contacts.hpp"

#include <algorithm>
#include <cstring>

namespace hscell::dem {

void KeptContacts::put(std::size_t s, const KeptContact& c) {
  pair[s] = c.pair, owner[s] = c.owner, partner[s] = c.partner;
  ri[s] = c.ri, rj[s] = c.rj, meff[s] = c.meff;
  ux[s] = c.u.x, uy[s] = c.u.y, uz[s] = c.u.z;
}

void KeptContacts::lay_out(const std::vector<KeptContact>& contacts, std::uint32_t k_begin, std::uint32_t k_end) {
  const std::size_t nb = std::max<std::size_t>(1, (contacts.size() + kFill - 1) / kFill), slots = nb * kBlock;
  for (auto* a : {&pair, &owner, &partner}) a->assign(slots, 0);
  for (auto* a : {&ri, &rj, &meff, &ux, &uy, &uz}) a->assign(slots, 0.0);
  used.assign(nb, 0);
  first_pair.assign(nb + 1, k_end);
  first_pair[0] = k_begin;
  for (std::size_t q = 0; q < contacts.size(); ++q) {
    const std::size_t b = q / kFill;
    if (q % kFill == 0 && b > 0) first_pair[b] = contacts[q].pair;
    put(b * kBlock + q % kFill, contacts[q]);
    ++used[b];
  }
}

void KeptContacts::edit(const std::uint32_t* now, std::size_t count, const ContactSource& src, const PairOutputs& outputs) {
  // The contacts now[c, e) of a block's pairs merged with the u it holds from slot s0 on.
  auto merge = [&](std::size_t s0, std::size_t u, std::size_t c, std::size_t e) {
    const std::uint32_t* old = pair.data() + s0;
    std::size_t a = 0;
    for (std::size_t q = c; q < e; ++q) {
      for (; a < u && old[a] < now[q]; ++a) outputs.clear(old[a]);  // ended
      if (a < u && old[a] == now[q]) merged.push_back(at(s0 + a++));
      else merged.push_back(src.contact(now[q], {}));
    }
    for (; a < u; ++a) outputs.clear(old[a]);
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
    merged.clear();
    if (e - c > kBlock) {
      // No room: every block merged into one run, laid out anew.
      for (std::size_t d = 0, q = 0; d < blocks(); ++d) {
        std::size_t r = q;
        while (r < count && now[r] < first_pair[d + 1]) ++r;
        merge(d * kBlock, used[d], q, r);
        q = r;
      }
      return lay_out(merged, first_pair[0], first_pair[blocks()]);  // reads `merged`, writes the slots
    }
    merge(s0, u, c, e);
    for (std::size_t m = 0; m < merged.size(); ++m) put(s0 + m, merged[m]);
    used[b] = static_cast<std::uint32_t>(merged.size());
    c = e;
  }
}

void KeptContacts::scatter(Vec3* history, std::uint8_t* touch) const {
  for (std::size_t b = 0; b < blocks(); ++b)
    for (std::size_t s = b * kBlock, e = s + used[b]; s < e; ++s) {
      touch[pair[s]] = 1;
      history[pair[s]] = {ux[s], uy[s], uz[s]};
    }
}

}  // namespace hscell::dem
