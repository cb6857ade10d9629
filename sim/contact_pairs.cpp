#include "sim/contact_pairs.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <utility>

namespace tov {

namespace {

/// A pair's contact parameters, as MuJoCo 2.2 mixes them for a dynamic pair of two geoms.
struct PairParameters {
  int condim = 3;
  std::array<double, 5> friction{};  // tangent 1, 2, spin, roll 1, 2
  std::array<double, mjNREF> solref{};
  std::array<double, mjNIMP> solimp{};
  double margin = 0.0, gap = 0.0;
};

PairParameters mixedParameters(const mjModel* m, int g1, int g2) {
  PairParameters p;
  std::array<double, 3> friction{};
  if (m->geom_priority[g1] != m->geom_priority[g2]) {
    // The higher priority's parameters, whole.
    const int g = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
    p.condim = m->geom_condim[g];
    p.gap = m->geom_gap[g];
    for (int i = 0; i < mjNREF; ++i) p.solref[i] = m->geom_solref[mjNREF * g + i];
    for (int i = 0; i < mjNIMP; ++i) p.solimp[i] = m->geom_solimp[mjNIMP * g + i];
    for (int i = 0; i < 3; ++i) friction[i] = m->geom_friction[3 * g + i];
  } else {
    p.condim = std::max(m->geom_condim[g1], m->geom_condim[g2]);
    p.gap = std::max(m->geom_gap[g1], m->geom_gap[g2]);
    const double s1 = m->geom_solmix[g1], s2 = m->geom_solmix[g2];
    double mix = 0.5;
    if (s1 >= mjMINVAL && s2 >= mjMINVAL)
      mix = s1 / (s1 + s2);
    else if (s1 < mjMINVAL && s2 >= mjMINVAL)
      mix = 0.0;
    else if (s1 >= mjMINVAL && s2 < mjMINVAL)
      mix = 1.0;
    const double* r1 = m->geom_solref + mjNREF * g1;
    const double* r2 = m->geom_solref + mjNREF * g2;
    for (int i = 0; i < mjNREF; ++i)  // standard references mix, direct ones take the minimum
      p.solref[i] = r1[0] > 0 && r2[0] > 0 ? mix * r1[i] + (1 - mix) * r2[i] : std::min(r1[i], r2[i]);
    for (int i = 0; i < mjNIMP; ++i) {  // as mju_scl then mju_addToScl: two roundings, in this order
      p.solimp[i] = m->geom_solimp[mjNIMP * g1 + i] * mix;
      p.solimp[i] += m->geom_solimp[mjNIMP * g2 + i] * (1 - mix);
    }
    for (int i = 0; i < 3; ++i) friction[i] = std::max(m->geom_friction[3 * g1 + i], m->geom_friction[3 * g2 + i]);
  }
  p.friction = {friction[0], friction[0], friction[1], friction[2], friction[2]};
  p.margin = std::max(m->geom_margin[g1], m->geom_margin[g2]);
  return p;
}

bool sameParameters(const mjModel* m, int k, const PairParameters& p) {
  auto same = [](const double* a, const double* b, int n) { return std::memcmp(a, b, sizeof(double) * n) == 0; };
  return m->pair_dim[k] == p.condim && same(m->pair_friction + 5 * k, p.friction.data(), 5) &&
         same(m->pair_solref + mjNREF * k, p.solref.data(), mjNREF) &&
         same(m->pair_solimp + mjNIMP * k, p.solimp.data(), mjNIMP) && m->pair_margin[k] == p.margin &&
         m->pair_gap[k] == p.gap;
}

/// Doubles in MJCF that read back to the same bits.
std::string exact(const double* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    std::array<char, 32> buf{};
    std::snprintf(buf.data(), buf.size(), "%.17g", v[i]);
    s += (i ? " " : "") + std::string(buf.data());
  }
  return s;
}

bool excluded(const mjModel* m, int b1, int b2) {
  const int signature = ((b1 + 1) << 16) + b2 + 1;
  for (int i = 0; i < m->nexclude; ++i)
    if (m->exclude_signature[i] == signature) return true;
  return false;
}

/// Reorders the compiled pairs (the compiler sorts them by body pair only, not stably) into
/// `order[i]` = the compiled index of the i-th pair wanted.
void permutePairs(mjModel* m, const std::vector<int>& order) {
  auto permute = [&](auto* values, int width) {
    using T = std::remove_reference_t<decltype(*values)>;
    const std::vector<T> old(values, values + static_cast<size_t>(m->npair) * width);
    for (size_t i = 0; i < order.size(); ++i)
      for (int k = 0; k < width; ++k) values[i * width + k] = old[static_cast<size_t>(order[i]) * width + k];
  };
  permute(m->pair_dim, 1);
  permute(m->pair_geom1, 1);
  permute(m->pair_geom2, 1);
  permute(m->pair_signature, 1);
  permute(m->pair_solref, mjNREF);
  permute(m->pair_solimp, mjNIMP);
  permute(m->pair_margin, 1);
  permute(m->pair_gap, 1);
  permute(m->pair_friction, 5);
  permute(m->name_pairadr, 1);
}

}  // namespace

std::vector<ContactPair> dynamicContactPairs(const mjModel* m) {
  std::vector<ContactPair> pairs;
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT);
  for (int b1 = 0; b1 < m->nbody; ++b1) {
    for (int b2 = b1 + 1; b2 < m->nbody; ++b2) {
      const int w1 = m->body_weldid[b1], w2 = m->body_weldid[b2];
      if (w1 == w2) continue;  // welded together (both static included)
      const int parent1 = m->body_weldid[m->body_parentid[w1]], parent2 = m->body_weldid[m->body_parentid[w2]];
      if (filter_parent && w1 != 0 && w2 != 0 && (w1 == parent2 || w2 == parent1)) continue;
      if (excluded(m, b1, b2)) continue;
      for (int g1 = m->body_geomadr[b1]; g1 < m->body_geomadr[b1] + m->body_geomnum[b1]; ++g1)
        for (int g2 = m->body_geomadr[b2]; g2 < m->body_geomadr[b2] + m->body_geomnum[b2]; ++g2)
          if ((m->geom_contype[g1] & m->geom_conaffinity[g2]) || (m->geom_contype[g2] & m->geom_conaffinity[g1]))
            pairs.push_back({g1, g2});
    }
  }
  return pairs;
}

MjModelPtr loadModelWithContactPairs(const std::string& path) {
  MjModelPtr dynamic = loadModel(path);
  const mjModel* m = dynamic.get();
  if (m->opt.collision != mjCOL_ALL || m->npair > 0) return dynamic;
  const std::vector<ContactPair> pairs = dynamicContactPairs(m);
  std::vector<PairParameters> parameters;
  const std::filesystem::path file(path);
  std::string xml = "<mujoco model=\"" + std::string(m->names) + "\">\n  <include file=\"" + file.filename().string() +
                    "\"/>\n  <contact>\n";
  for (const ContactPair& p : pairs) {
    const char* name1 = mj_id2name(m, mjOBJ_GEOM, p.geom1);
    const char* name2 = mj_id2name(m, mjOBJ_GEOM, p.geom2);
    if (!name1 || !name2) return dynamic;  // <pair> names its geoms
    const PairParameters& q = parameters.emplace_back(mixedParameters(m, p.geom1, p.geom2));
    xml += "    <pair geom1=\"" + std::string(name1) + "\" geom2=\"" + name2 + "\" condim=\"" +
           std::to_string(q.condim) + "\" friction=\"" + exact(q.friction.data(), 5) + "\" solref=\"" +
           exact(q.solref.data(), mjNREF) + "\" solimp=\"" + exact(q.solimp.data(), mjNIMP) + "\" margin=\"" +
           exact(&q.margin, 1) + "\" gap=\"" + exact(&q.gap, 1) + "\"/>\n";
  }
  xml += "  </contact>\n</mujoco>\n";
  // Beside the file, so that MuJoCo resolves its includes from the same folder.
  const std::string name = (file.parent_path() / (file.stem().string() + ".contact_pairs.xml")).string();
  MjModelPtr explicit_pairs = loadModelFromString(xml, name, path + " with its contact pairs");
  mjModel* e = explicit_pairs.get();
  const bool same_model = e->nbody == m->nbody && e->ngeom == m->ngeom && e->nq == m->nq && e->nv == m->nv &&
                          e->nu == m->nu && e->nkey == m->nkey && std::strcmp(e->names, m->names) == 0;
  if (!same_model || e->npair != static_cast<int>(pairs.size())) return dynamic;
  std::map<std::pair<int, int>, int> compiled;
  for (int k = 0; k < e->npair; ++k) compiled[{e->pair_geom1[k], e->pair_geom2[k]}] = k;
  std::vector<int> order;
  for (const ContactPair& p : pairs) {
    const auto it = compiled.find({p.geom1, p.geom2});
    if (it == compiled.end()) return dynamic;
    order.push_back(it->second);
  }
  permutePairs(e, order);
  for (size_t i = 0; i < pairs.size(); ++i)
    if (!sameParameters(e, static_cast<int>(i), parameters[i])) return dynamic;
  e->opt.collision = mjCOL_PAIR;
  return explicit_pairs;
}

}  // namespace tov
