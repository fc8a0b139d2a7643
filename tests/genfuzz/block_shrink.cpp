// The JSON form of a random design, re-typing after an edit, dead-code removal, and the
// mutations that shrink a failing design towards a minimal reproducer.
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>

#include "tests/genfuzz/block_gen.hpp"
#include "tests/genfuzz/block_rules.hpp"

namespace genfuzz {

using nlohmann::json;

// ---- JSON ----

namespace {

std::string u128_hex(u128 v) {
  return fmt::format("{:x}:{:x}", static_cast<std::uint64_t>(v >> 64), static_cast<std::uint64_t>(v));
}
u128 u128_parse(const std::string& s) {
  const auto colon = s.find(':');
  return (static_cast<u128>(std::stoull(s.substr(0, colon), nullptr, 16)) << 64) | std::stoull(s.substr(colon + 1), nullptr, 16);
}
json ty_json(const ty& t) { return json::array({t.fixed, t.w, t.i, t.s}); }
ty ty_parse(const json& j) { return ty{j[0].get<bool>(), j[1].get<int>(), j[2].get<int>(), j[3].get<bool>()}; }
json operand_json(const operand& a) {
  if (!a.is_const()) return a.v;
  return json{{"form", a.form}, {"lit", a.lit}, {"t", ty_json(a.t)}, {"bits", u128_hex(a.bits)}};
}
operand operand_parse(const json& j) {
  operand a;
  if (j.is_number()) {
    a.v = j.get<int>();
    return a;
  }
  a.form = j["form"];
  a.lit = j["lit"];
  a.t = ty_parse(j["t"]);
  a.bits = u128_parse(j["bits"]);
  return a;
}
json stmts_json(const std::vector<stmt>& list);
json stmt_json(const stmt& s) {
  json j{{"k", static_cast<int>(s.kind)}};
  auto put = [&](const char* k, auto v, auto none) {
    if (v != none) j[k] = v;
  };
  put("id", s.id, -1);
  put("o", static_cast<int>(s.o), static_cast<int>(op::zero));
  if (!s.a.empty()) {
    j["a"] = json::array();
    for (const auto& a : s.a) j["a"].push_back(operand_json(a));
  }
  put("p0", s.p0, 0LL);
  put("p1", s.p1, 0LL);
  if (!(s.target == ty{})) j["target"] = ty_json(s.target);
  put("q", s.q, 0);
  put("ov", s.ov, 0);
  put("name", s.name, std::string());
  put("obj", s.obj, -1);
  put("elem", s.elem, -1);
  if (s.has_src) j["src"] = operand_json(s.src);
  if (!s.conds.empty()) j["conds"] = s.conds;
  if (!s.bodies.empty()) {
    j["bodies"] = json::array();
    for (const auto& b : s.bodies) j["bodies"].push_back(stmts_json(b));
  }
  put("form", s.form, 0);
  if (!s.ids.empty()) j["ids"] = s.ids;
  if (!s.args.empty()) {
    j["args"] = json::array();
    for (const auto& a : s.args) j["args"].push_back(operand_json(a));
  }
  if (!s.rets.empty()) j["rets"] = s.rets;
  return j;
}
json stmts_json(const std::vector<stmt>& list) {
  json j = json::array();
  for (const auto& s : list) j.push_back(stmt_json(s));
  return j;
}
std::vector<stmt> stmts_parse(const json& j);
stmt stmt_parse(const json& j) {
  stmt s;
  s.kind = static_cast<sk>(j["k"].get<int>());
  s.id = j.value("id", -1);
  s.o = static_cast<op>(j.value("o", static_cast<int>(op::zero)));
  if (j.contains("a"))
    for (const auto& a : j["a"]) s.a.push_back(operand_parse(a));
  s.p0 = j.value("p0", 0LL);
  s.p1 = j.value("p1", 0LL);
  if (j.contains("target")) s.target = ty_parse(j["target"]);
  s.q = j.value("q", 0);
  s.ov = j.value("ov", 0);
  s.name = j.value("name", std::string());
  s.obj = j.value("obj", -1);
  s.elem = j.value("elem", -1);
  if (j.contains("src")) {
    s.src = operand_parse(j["src"]);
    s.has_src = true;
  }
  if (j.contains("conds")) s.conds = j["conds"].get<std::vector<int>>();
  if (j.contains("bodies"))
    for (const auto& b : j["bodies"]) s.bodies.push_back(stmts_parse(b));
  s.form = j.value("form", 0);
  if (j.contains("ids")) s.ids = j["ids"].get<std::vector<int>>();
  if (j.contains("args"))
    for (const auto& a : j["args"]) s.args.push_back(operand_parse(a));
  if (j.contains("rets")) s.rets = j["rets"].get<std::vector<int>>();
  return s;
}
std::vector<stmt> stmts_parse(const json& j) {
  std::vector<stmt> v;
  for (const auto& s : j) v.push_back(stmt_parse(s));
  return v;
}

}  // namespace

json to_json(const design& d) {
  json j{{"seed", d.seed}, {"features", d.features}, {"blocks", json::array()}};
  for (const auto& b : d.blocks) {
    json jb{{"tmpl", b.tmpl}, {"module", b.module_name}, {"alive", b.alive}, {"objects", json::array()},
            {"values", json::array()}, {"body", stmts_json(b.body)}};
    for (const auto& o : b.objects) {
      json jo{{"kind", static_cast<int>(o.kind)}, {"cxx", o.cxx}, {"name", o.hname}, {"t", ty_json(o.t)}, {"alive", o.alive}};
      if (o.count) jo["count"] = o.count;
      if (!o.init.empty()) {
        jo["init"] = json::array();
        for (auto v : o.init) jo["init"].push_back(u128_hex(v));
      }
      if (o.kind == ok::ram) jo["ram"] = json::array({o.depth, o.ram_kind, o.rule});
      if (o.kind == ok::pipeline) jo["stages"] = o.stages;
      if (o.block >= 0) jo["block"] = o.block;
      if (o.parent >= 0) jo["parent"] = o.parent;
      if (o.leaf >= 0) jo["leaf"] = o.leaf;
      if (o.role) jo["role"] = o.role;
      jb["objects"].push_back(jo);
    }
    for (const auto& t : b.values) jb["values"].push_back(ty_json(t));
    j["blocks"].push_back(jb);
  }
  return j;
}

design from_json(const json& j) {
  design d;
  d.seed = j["seed"];
  d.features = j.value("features", std::string());
  for (const auto& jb : j["blocks"]) {
    block b;
    b.tmpl = jb["tmpl"];
    b.module_name = jb["module"];
    b.alive = jb["alive"];
    for (const auto& jo : jb["objects"]) {
      object o;
      o.kind = static_cast<ok>(jo["kind"].get<int>());
      o.cxx = jo["cxx"];
      o.hname = jo["name"];
      o.t = ty_parse(jo["t"]);
      o.alive = jo["alive"];
      o.count = jo.value("count", 0);
      if (jo.contains("init"))
        for (const auto& v : jo["init"]) o.init.push_back(u128_parse(v));
      if (jo.contains("ram")) {
        o.depth = jo["ram"][0];
        o.ram_kind = jo["ram"][1];
        o.rule = jo["ram"][2];
      }
      o.stages = jo.value("stages", 0);
      o.block = jo.value("block", -1);
      o.parent = jo.value("parent", -1);
      o.leaf = jo.value("leaf", -1);
      o.role = jo.value("role", 0);
      b.objects.push_back(o);
    }
    for (const auto& t : jb["values"]) b.values.push_back(ty_parse(t));
    b.body = stmts_parse(jb["body"]);
    d.blocks.push_back(std::move(b));
  }
  return d;
}

// ---- walking statements ----

namespace {

void for_each_stmt(std::vector<stmt>& list, const std::function<void(stmt&)>& f) {
  for (auto& s : list) {
    f(s);
    for (auto& b : s.bodies) for_each_stmt(b, f);
  }
}
void for_each_stmt(const std::vector<stmt>& list, const std::function<void(const stmt&)>& f) {
  for (const auto& s : list) {
    f(s);
    for (const auto& b : s.bodies) for_each_stmt(b, f);
  }
}

// Value ids a statement reads (not those in its bodies).
std::vector<int> uses(const stmt& s) {
  std::vector<int> u;
  auto add = [&](const operand& a) {
    if (!a.is_const()) u.push_back(a.v);
  };
  for (const auto& a : s.a) add(a);
  for (const auto& a : s.args) add(a);
  if (s.has_src) add(s.src);
  for (int c : s.conds)
    if (c >= 0) u.push_back(c);
  for (int r : s.rets) u.push_back(r);
  return u;
}

// Objects of a stream member's leaves and child ports follow their member's type.
void sync_objects(design& d, block& b) {
  for (auto& o : b.objects) {
    if ((o.kind == ok::in || o.kind == ok::out) && o.parent >= 0 && o.role == 2) o.t = b.objects[static_cast<std::size_t>(o.parent)].t;
    if (o.kind == ok::child_in || o.kind == ok::child_out) {
      const object& child = b.objects[static_cast<std::size_t>(o.parent)];
      const object& leaf = d.blocks[static_cast<std::size_t>(child.block)].objects[static_cast<std::size_t>(o.leaf)];
      o.t = leaf.t;
      o.count = leaf.count;
      o.alive = leaf.alive && child.alive;
    }
  }
}

bool retype_list(block& b, std::vector<stmt>& list) {
  for (auto& s : list) {
    switch (s.kind) {
      case sk::def: {
        if (s.o == op::read) {
          const object& o = b.objects[static_cast<std::size_t>(s.obj)];
          if (!o.alive || (s.elem >= 0 && s.elem >= o.count) || (s.elem < 0 && o.count)) return false;
          s.target = o.t;
          b.values[static_cast<std::size_t>(s.id)] = o.t;
          break;
        }
        std::vector<ty> types;
        for (const auto& a : s.a) types.push_back(a.is_const() ? const_type(a) : b.values[static_cast<std::size_t>(a.v)]);
        const auto t = result_type(s, types);
        if (!t) return false;
        b.values[static_cast<std::size_t>(s.id)] = *t;
        break;
      }
      case sk::when:
        for (int c : s.conds)
          if (c >= 0 && !b.values[static_cast<std::size_t>(c)].is_bit()) return false;
        for (auto& body : s.bodies)
          if (!retype_list(b, body)) return false;
        break;
      case sk::pipeline: {
        if (!retype_list(b, s.bodies[0])) return false;
        int stages = 0;
        for (const auto& x : s.bodies[0]) stages += x.kind == sk::stage ? 1 : 0;
        if (stages != b.objects[static_cast<std::size_t>(s.obj)].stages) return false;
        for (std::size_t k = 0; k < s.rets.size(); ++k)
          b.values[static_cast<std::size_t>(s.ids[k + 2])] = b.values[static_cast<std::size_t>(s.rets[k])];
        break;
      }
      default: break;
    }
  }
  return true;
}

}  // namespace

bool retype(design& d) {
  for (auto& b : d.blocks) {
    if (!b.alive) continue;
    sync_objects(d, b);
    if (!retype_list(b, b.body)) return false;
  }
  return true;
}

// ---- dead code ----

namespace {

// Liveness in one block; ports, ticks and child inputs are observable, the rest is live
// only through them.
void dce_block(block& b) {
  std::vector<bool> live_value(b.values.size(), false), live_obj(b.objects.size(), false);
  for (std::size_t k = 0; k < b.objects.size(); ++k) {
    const object& o = b.objects[k];
    if (!o.alive) continue;
    if (o.kind == ok::out || o.kind == ok::child || o.kind == ok::child_in || o.kind == ok::in || o.kind == ok::stream_in ||
        o.kind == ok::stream_out || o.kind == ok::child_out)
      live_obj[k] = true;
  }
  auto obj_live = [&](int o) { return o >= 0 && live_obj[static_cast<std::size_t>(o)]; };
  // Whether a statement has an effect that matters, given what is live so far.
  std::function<bool(const stmt&)> effect = [&](const stmt& s) -> bool {
    switch (s.kind) {
      case sk::def: return live_value[static_cast<std::size_t>(s.id)];
      case sk::local: return obj_live(s.obj);
      case sk::assign: return obj_live(s.obj);
      case sk::ram_read:
      case sk::ram_write:
      case sk::ram_access: return obj_live(s.obj);
      case sk::pipeline: return obj_live(s.obj);
      case sk::tick: return true;
      case sk::stage: return true;
      case sk::scope: return true;
      case sk::when:
        for (const auto& body : s.bodies)
          for (const auto& x : body)
            if (x.kind != sk::scope && effect(x)) return true;
        return false;
    }
    return false;
  };
  bool changed = true;
  while (changed) {
    changed = false;
    for_each_stmt(b.body, [&](const stmt& s) {
      if (!effect(s)) return;
      for (int v : uses(s)) {
        if (!live_value[static_cast<std::size_t>(v)]) {
          live_value[static_cast<std::size_t>(v)] = true;
          changed = true;
        }
      }
      // A live read keeps its object: a register keeps its next, a memory its accesses.
      if (s.kind == sk::def && s.o == op::read && !live_obj[static_cast<std::size_t>(s.obj)]) {
        live_obj[static_cast<std::size_t>(s.obj)] = true;
        changed = true;
      }
      if (s.kind == sk::pipeline) {
        for (std::size_t k = 0; k < s.ids.size(); ++k) {
          // A pipeline's valid and ready are kept with it (they cost nothing).
          (void)k;
        }
      }
    });
    // A pipeline is live when any of its results is.
    for_each_stmt(b.body, [&](const stmt& s) {
      if (s.kind != sk::pipeline || obj_live(s.obj)) return;
      for (int id : s.ids)
        if (live_value[static_cast<std::size_t>(id)]) {
          live_obj[static_cast<std::size_t>(s.obj)] = true;
          changed = true;
        }
    });
  }
  std::function<void(std::vector<stmt>&)> sweep = [&](std::vector<stmt>& list) {
    std::vector<stmt> kept;
    for (auto& s : list) {
      if (s.kind == sk::scope || s.kind == sk::stage || s.kind == sk::tick) {
        kept.push_back(std::move(s));
        continue;
      }
      if (!effect(s)) continue;
      for (auto& body : s.bodies) sweep(body);
      kept.push_back(std::move(s));
    }
    list = std::move(kept);
  };
  sweep(b.body);
  for (std::size_t k = 0; k < b.objects.size(); ++k) {
    object& o = b.objects[k];
    if ((o.kind == ok::reg || o.kind == ok::ram || o.kind == ok::pipeline || o.kind == ok::local) && !live_obj[k]) o.alive = false;
  }
}

}  // namespace

void remove_dead_code(design& d) {
  for (auto& b : d.blocks)
    if (b.alive) dce_block(b);
  // Blocks no longer instantiated.
  for (int k = static_cast<int>(d.blocks.size()) - 1; k >= 0; --k) {
    bool used = k == d.top();
    for (const auto& p : d.blocks) {
      if (!p.alive) continue;
      for (const auto& o : p.objects)
        if (o.alive && o.kind == ok::child && o.block == k) used = true;
    }
    d.blocks[static_cast<std::size_t>(k)].alive = used;
  }
}

// ---- size ----

std::size_t size_of(const design& d) {
  std::size_t n = 0;
  for (const auto& b : d.blocks) {
    if (!b.alive) continue;
    n += 20;
    for (const auto& o : b.objects) {
      if (!o.alive) continue;
      n += 4 + static_cast<std::size_t>(o.t.w * std::max(1, o.count)) / 8;
      if (o.kind == ok::ram) n += static_cast<std::size_t>(o.depth) / 4 + o.init.size();
      if (o.kind == ok::pipeline) n += static_cast<std::size_t>(o.stages) * 2;
      if (o.kind == ok::child) n += 4;
    }
    for_each_stmt(b.body, [&](const stmt& s) {
      if (s.kind == sk::def) {
        n += (s.o == op::zero || s.o == op::read) ? 1 : (s.o == op::resize && s.q == 0 && s.ov == 0 ? 3 : 4);
        n += static_cast<std::size_t>(b.values[static_cast<std::size_t>(s.id)].w) / 16;
        n += s.name.empty() ? 0 : 1;
        for (const auto& a : s.a) n += a.is_const() ? 1 : 0;
      } else if (s.kind != sk::stage) {
        n += 3;
      }
    });
  }
  return n;
}

std::string describe(const design& d) {
  std::map<std::string, int> ops;
  int blocks = 0, stmts = 0, regs = 0, rams = 0, pipes = 0, children = 0, whens = 0, ports = 0, maxw = 0;
  for (const auto& b : d.blocks) {
    if (!b.alive) continue;
    ++blocks;
    for (const auto& o : b.objects) {
      if (!o.alive) continue;
      regs += o.kind == ok::reg;
      rams += o.kind == ok::ram;
      pipes += o.kind == ok::pipeline;
      children += o.kind == ok::child;
      ports += (o.kind == ok::in || o.kind == ok::out) ? 1 : 0;
      maxw = std::max(maxw, o.t.w);
    }
    for_each_stmt(b.body, [&](const stmt& s) {
      ++stmts;
      whens += s.kind == sk::when;
      if (s.kind == sk::def && s.o != op::read) ++ops[op_text(s.o)];
    });
  }
  std::string s = fmt::format("{} block(s), {} statements, {} ports, {} registers, {} memories, {} pipelines, {} instances, {} whens, widest {} bits; operators:",
                              blocks, stmts, ports, regs, rams, pipes, children, whens, maxw);
  for (const auto& [k, n] : ops) s += fmt::format(" {}x{}", k, n);
  return s;
}

// ---- shrinking ----

namespace {

// The value ids a list defines (for replacing a removed part's results by zeros).
stmt zero_def(int id, const ty& t) {
  stmt z;
  z.kind = sk::def;
  z.o = op::zero;
  z.id = id;
  z.target = t;
  return z;
}

// Replaces the reads of an object (and a pipeline's results) by zeros of their type, and
// drops the statements that write it.
void remove_object(block& b, int obj) {
  b.objects[static_cast<std::size_t>(obj)].alive = false;
  for (std::size_t k = 0; k < b.objects.size(); ++k) {
    if (b.objects[k].parent == obj) b.objects[k].alive = false;
  }
  std::function<void(std::vector<stmt>&)> edit = [&](std::vector<stmt>& list) {
    std::vector<stmt> kept;
    for (auto& s : list) {
      const bool dead_obj = s.obj >= 0 && !b.objects[static_cast<std::size_t>(s.obj)].alive;
      if (s.kind == sk::def && s.o == op::read && dead_obj) {
        kept.push_back(zero_def(s.id, b.values[static_cast<std::size_t>(s.id)]));
        continue;
      }
      if (s.kind == sk::pipeline && dead_obj) {
        for (int id : s.ids) kept.push_back(zero_def(id, b.values[static_cast<std::size_t>(id)]));
        continue;
      }
      if (dead_obj && (s.kind == sk::assign || s.kind == sk::ram_read || s.kind == sk::ram_write || s.kind == sk::ram_access ||
                       s.kind == sk::tick || s.kind == sk::local))
        continue;
      for (auto& body : s.bodies) edit(body);
      kept.push_back(std::move(s));
    }
    list = std::move(kept);
  };
  edit(b.body);
}

// Statement lists of a block in a fixed order (the body first, then nested bodies).
void lists_of(std::vector<stmt>& list, std::vector<std::vector<stmt>*>& out) {
  out.push_back(&list);
  for (auto& s : list)
    for (auto& b : s.bodies) lists_of(b, out);
}

// The name of a port leaf in the netlist (an array element gets _<index>).
std::string port_name_of(const object& o, int elem) {
  return elem >= 0 ? fmt::format("{}_{}", o.hname, elem) : o.hname;
}

struct mutation {
  std::function<bool(design&)> apply;  // false: not applicable
};

std::vector<mutation> mutations(const design& d, const std::string& failing_port) {
  std::vector<mutation> m;
  const int top = d.top();
  // 1. Keep only the failing output of the top (plain outputs; stream leaves are left undriven).
  if (!failing_port.empty()) {
    m.push_back({[top, failing_port](design& x) {
      block& b = x.blocks[static_cast<std::size_t>(top)];
      bool any = false;
      for (std::size_t k = 0; k < b.objects.size(); ++k) {
        object& o = b.objects[k];
        if (!o.alive || o.kind != ok::out) continue;
        bool keep = false;
        for (int e = o.count ? 0 : -1; e < std::max(0, o.count); ++e) keep = keep || port_name_of(o, e) == failing_port;
        if (keep) continue;
        any = true;
        if (o.parent >= 0) {
          // A stream leaf: drop its assignments (it reads zero).
          std::function<void(std::vector<stmt>&)> drop = [&](std::vector<stmt>& list) {
            list.erase(std::remove_if(list.begin(), list.end(), [&](const stmt& s) { return s.kind == sk::assign && s.obj == static_cast<int>(k); }), list.end());
            for (auto& s : list)
              for (auto& body : s.bodies) drop(body);
          };
          drop(b.body);
        } else {
          remove_object(b, static_cast<int>(k));
        }
      }
      return any;
    }});
  }
  // Statement chunks of one list (chunk sizes from half the list down to `smallest`).
  auto chunks = [&](int bi, std::size_t li, std::size_t n, std::size_t smallest) {
    for (std::size_t chunk = std::max<std::size_t>(1, n / 2); chunk >= smallest; chunk /= 2) {
      for (std::size_t from = 0; from < n; from += chunk) {
        m.push_back({[bi, li, from, chunk](design& x) {
          std::vector<std::vector<stmt>*> ls;
          lists_of(x.blocks[static_cast<std::size_t>(bi)].body, ls);
          if (li >= ls.size()) return false;
          auto& list = *ls[li];
          bool any = false;
          std::vector<stmt> kept;
          for (std::size_t k = 0; k < list.size(); ++k) {
            const stmt& s = list[k];
            const bool removable = s.kind == sk::assign || s.kind == sk::when || s.kind == sk::ram_read ||
                                   s.kind == sk::ram_write || s.kind == sk::ram_access || s.kind == sk::scope;
            if (k >= from && k < from + chunk && removable) {
              any = true;
              continue;
            }
            kept.push_back(list[k]);
          }
          list = std::move(kept);
          return any;
        }});
      }
      if (chunk <= 1) break;
    }
  };
  // 2. Big cuts first: halves and quarters of each block's top-level statements.
  for (int bi = static_cast<int>(d.blocks.size()) - 1; bi >= 0; --bi) {
    if (!d.blocks[static_cast<std::size_t>(bi)].alive) continue;
    const std::size_t n = d.blocks[static_cast<std::size_t>(bi)].body.size();
    if (n >= 8) chunks(bi, 0, n, std::max<std::size_t>(2, n / 4));
  }
  // 3. Whole parts: children, then halves of the other parts, then one part at a time.
  for (int bi = static_cast<int>(d.blocks.size()) - 1; bi >= 0; --bi) {
    const block& b = d.blocks[static_cast<std::size_t>(bi)];
    if (!b.alive) continue;
    std::vector<int> parts;
    for (int k = 0; k < static_cast<int>(b.objects.size()); ++k) {
      const object& o = b.objects[static_cast<std::size_t>(k)];
      if (!o.alive || o.parent >= 0) continue;
      if (o.kind == ok::child) {
        m.push_back({[bi, k](design& x) {
          remove_object(x.blocks[static_cast<std::size_t>(bi)], k);
          return true;
        }});
      }
      if (o.kind == ok::pipeline || o.kind == ok::ram || o.kind == ok::reg || (bi == top && (o.kind == ok::in || o.kind == ok::out)))
        parts.push_back(k);
    }
    for (std::size_t group = parts.size() / 2; group >= 2; group /= 2) {
      for (std::size_t from = 0; from < parts.size(); from += group) {
        std::vector<int> some(parts.begin() + static_cast<long>(from), parts.begin() + static_cast<long>(std::min(parts.size(), from + group)));
        m.push_back({[bi, some](design& x) {
          for (int k : some) remove_object(x.blocks[static_cast<std::size_t>(bi)], k);
          return true;
        }});
      }
    }
  }
  // 4. One part at a time: children, pipelines, memories, registers, then ports.
  for (int bi = static_cast<int>(d.blocks.size()) - 1; bi >= 0; --bi) {
    const block& b = d.blocks[static_cast<std::size_t>(bi)];
    if (!b.alive) continue;
    for (ok kind : {ok::pipeline, ok::ram, ok::reg, ok::stream_out, ok::stream_in, ok::out, ok::in}) {
      for (int k = 0; k < static_cast<int>(b.objects.size()); ++k) {
        const object& o = b.objects[static_cast<std::size_t>(k)];
        if (!o.alive || o.kind != kind || o.parent >= 0) continue;
        if (bi != top && (kind == ok::in || kind == ok::out || kind == ok::stream_in || kind == ok::stream_out)) {
          // A child's port: the parents' views of it go too.
          m.push_back({[bi, k](design& x) {
            remove_object(x.blocks[static_cast<std::size_t>(bi)], k);
            for (auto& p : x.blocks) {
              for (int c = 0; c < static_cast<int>(p.objects.size()); ++c) {
                const object& po = p.objects[static_cast<std::size_t>(c)];
                if (!po.alive || (po.kind != ok::child_in && po.kind != ok::child_out)) continue;
                const object& inst = p.objects[static_cast<std::size_t>(po.parent)];
                if (inst.block != bi) continue;
                const object& leaf = x.blocks[static_cast<std::size_t>(bi)].objects[static_cast<std::size_t>(po.leaf)];
                if (!leaf.alive) remove_object(p, c);
              }
            }
            return true;
          }});
          continue;
        }
        m.push_back({[bi, k](design& x) {
          remove_object(x.blocks[static_cast<std::size_t>(bi)], k);
          return true;
        }});
      }
    }
  }
  // 5. Statements: chunks of every list, down to single statements.
  for (int bi = static_cast<int>(d.blocks.size()) - 1; bi >= 0; --bi) {
    if (!d.blocks[static_cast<std::size_t>(bi)].alive) continue;
    design copy = d;
    std::vector<std::vector<stmt>*> lists;
    lists_of(copy.blocks[static_cast<std::size_t>(bi)].body, lists);
    for (std::size_t li = 0; li < lists.size(); ++li) chunks(bi, li, lists[li]->size(), 1);
  }
  // 6. when(): one branch's body in place of the chain; a branch dropped.
  for (int bi = static_cast<int>(d.blocks.size()) - 1; bi >= 0; --bi) {
    if (!d.blocks[static_cast<std::size_t>(bi)].alive) continue;
    design copy = d;
    std::vector<std::vector<stmt>*> lists;
    lists_of(copy.blocks[static_cast<std::size_t>(bi)].body, lists);
    for (std::size_t li = 0; li < lists.size(); ++li) {
      for (std::size_t si = 0; si < lists[li]->size(); ++si) {
        const stmt& s = (*lists[li])[si];
        if (s.kind != sk::when) continue;
        for (std::size_t br = 0; br < s.bodies.size(); ++br) {
          for (int mode = 0; mode < 2; ++mode) {
            m.push_back({[bi, li, si, br, mode](design& x) {
              std::vector<std::vector<stmt>*> ls;
              lists_of(x.blocks[static_cast<std::size_t>(bi)].body, ls);
              if (li >= ls.size() || si >= ls[li]->size()) return false;
              auto& list = *ls[li];
              stmt w = list[si];
              if (w.kind != sk::when || br >= w.bodies.size()) return false;
              if (mode == 0) {
                // Hoist: the branch runs unconditionally (scopes inside it would leak: dropped).
                std::vector<stmt> body;
                for (auto& x2 : w.bodies[br])
                  if (x2.kind != sk::scope) body.push_back(x2);
                list.erase(list.begin() + static_cast<long>(si));
                list.insert(list.begin() + static_cast<long>(si), body.begin(), body.end());
              } else {
                if (w.bodies.size() < 2) return false;
                list[si].bodies.erase(list[si].bodies.begin() + static_cast<long>(br));
                list[si].conds.erase(list[si].conds.begin() + static_cast<long>(br));
                if (list[si].conds[0] < 0) return false;  // otherwise cannot come first
                list[si].form = 0;
              }
              return true;
            }});
          }
        }
      }
    }
  }
  // 7. Definitions: a zero, or one of its operands converted to its type (latest first).
  for (int bi = static_cast<int>(d.blocks.size()) - 1; bi >= 0; --bi) {
    const block& b = d.blocks[static_cast<std::size_t>(bi)];
    if (!b.alive) continue;
    std::vector<std::pair<int, std::size_t>> defs;  // id, operand count
    for_each_stmt(b.body, [&](const stmt& s) {
      if (s.kind == sk::def && s.o != op::zero && s.o != op::read) defs.push_back({s.id, s.a.size()});
    });
    std::reverse(defs.begin(), defs.end());
    for (const auto& [id, count] : defs) {
      for (int k = -1; k < static_cast<int>(count); ++k) {
        m.push_back({[bi, id = id, k](design& x) {
          block& xb = x.blocks[static_cast<std::size_t>(bi)];
          bool done = false;
          for_each_stmt(xb.body, [&](stmt& s) {
            if (done || s.kind != sk::def || s.id != id) return;
            const ty t = xb.values[static_cast<std::size_t>(id)];
            if (k < 0) {
              s = zero_def(id, t);
              done = true;
              return;
            }
            const operand a = s.a[static_cast<std::size_t>(k)];
            if (a.is_const()) return;
            const ty from = xb.values[static_cast<std::size_t>(a.v)];
            if (!resize_ok(from, t, 0)) return;
            stmt r;
            r.kind = sk::def;
            r.id = id;
            r.o = op::resize;
            r.target = t;
            r.a = {a};
            s = r;
            done = true;
          });
          return done;
        }});
      }
    }
  }
  // 8. Narrower types of declared objects and conversion targets; fewer stages; shallower memories.
  for (int bi = static_cast<int>(d.blocks.size()) - 1; bi >= 0; --bi) {
    const block& b = d.blocks[static_cast<std::size_t>(bi)];
    if (!b.alive) continue;
    for (int k = 0; k < static_cast<int>(b.objects.size()); ++k) {
      const object& o = b.objects[static_cast<std::size_t>(k)];
      if (!o.alive) continue;
      const bool typed = (o.kind == ok::in || o.kind == ok::out) ? o.parent < 0
                                                                : (o.kind == ok::reg || o.kind == ok::local || o.kind == ok::ram ||
                                                                   o.kind == ok::stream_in || o.kind == ok::stream_out);
      if (typed && o.t.w > 1) {
        for (int w : {o.t.w / 2, o.t.w - 1}) {
          if (w < 1) continue;
          m.push_back({[bi, k, w](design& x) {
            object& xo = x.blocks[static_cast<std::size_t>(bi)].objects[static_cast<std::size_t>(k)];
            xo.t.w = w;
            for (auto& v : xo.init) v &= w >= 128 ? ~static_cast<u128>(0) : (static_cast<u128>(1) << w) - 1;
            return true;
          }});
        }
      }
      if (typed && o.t.fixed) {
        m.push_back({[bi, k](design& x) {
          object& xo = x.blocks[static_cast<std::size_t>(bi)].objects[static_cast<std::size_t>(k)];
          xo.t.fixed = false;
          xo.t.i = 0;
          return true;
        }});
      }
      if (o.count > 1) {
        m.push_back({[bi, k](design& x) {
          object& xo = x.blocks[static_cast<std::size_t>(bi)].objects[static_cast<std::size_t>(k)];
          xo.count = 1;
          return true;
        }});
      }
      if (o.kind == ok::pipeline && o.stages > 0) {
        m.push_back({[bi, k](design& x) {
          block& xb = x.blocks[static_cast<std::size_t>(bi)];
          bool done = false;
          for_each_stmt(xb.body, [&](stmt& s) {
            if (done || s.kind != sk::pipeline || s.obj != k) return;
            auto& body = s.bodies[0];
            for (std::size_t i = body.size(); i-- > 0;) {
              if (body[i].kind == sk::stage) {
                body.erase(body.begin() + static_cast<long>(i));
                done = true;
                break;
              }
            }
          });
          if (done) --xb.objects[static_cast<std::size_t>(k)].stages;
          return done;
        }});
      }
      if (o.kind == ok::ram && o.depth > 2) {
        m.push_back({[bi, k](design& x) {
          object& xo = x.blocks[static_cast<std::size_t>(bi)].objects[static_cast<std::size_t>(k)];
          xo.depth = std::max(2, xo.depth / 2);
          const std::size_t words = static_cast<std::size_t>(xo.depth * std::max(1, xo.count));
          if (xo.init.size() > words) xo.init.resize(words);
          return true;
        }});
      }
      if (o.kind == ok::ram && !o.init.empty()) {
        m.push_back({[bi, k](design& x) {
          x.blocks[static_cast<std::size_t>(bi)].objects[static_cast<std::size_t>(k)].init.clear();
          return true;
        }});
      }
    }
    for_each_stmt(b.body, [&](const stmt& s) {
      if (s.kind != sk::def || !(s.o == op::wrap || s.o == op::saturate || s.o == op::resize || s.o == op::zero) || s.target.w <= 1) return;
      const int id = s.id;
      m.push_back({[bi, id](design& x) {
        bool done = false;
        for_each_stmt(x.blocks[static_cast<std::size_t>(bi)].body, [&](stmt& t) {
          if (done || t.kind != sk::def || t.id != id) return;
          t.target.w = std::max(1, t.target.w / 2);
          done = true;
        });
        return done;
      }});
    });
    // Names: a plain name in place of each unusual one (the bug may not need it).
    for (int k = 0; k < static_cast<int>(b.objects.size()); ++k) {
      if (!b.objects[static_cast<std::size_t>(k)].alive || b.objects[static_cast<std::size_t>(k)].hname.empty() ||
          b.objects[static_cast<std::size_t>(k)].hname.rfind("n", 0) == 0)
        continue;
      m.push_back({[bi, k](design& x) {
        object& xo = x.blocks[static_cast<std::size_t>(bi)].objects[static_cast<std::size_t>(k)];
        xo.hname = fmt::format("n{}", k);
        for (auto& leaf : x.blocks[static_cast<std::size_t>(bi)].objects)
          if (leaf.parent == k && leaf.role) leaf.hname = xo.hname + (leaf.role == 1 ? "_valid" : leaf.role == 2 ? "_data" : "_ready");
        return true;
      }});
    }
    m.push_back({[bi](design& x) {
      block& xb = x.blocks[static_cast<std::size_t>(bi)];
      if (xb.module_name.rfind("m_", 0) == 0) return false;
      xb.module_name = fmt::format("m_{}", bi);
      return true;
    }});
    for_each_stmt(b.body, [&](const stmt& s) {
      if (s.kind != sk::def || s.name.empty()) return;
      const int id = s.id;
      m.push_back({[bi, id](design& x) {
        bool done = false;
        for_each_stmt(x.blocks[static_cast<std::size_t>(bi)].body, [&](stmt& t) {
          if (t.kind == sk::def && t.id == id && !t.name.empty()) {
            t.name.clear();
            done = true;
          }
        });
        return done;
      }});
    });
  }
  return m;
}

}  // namespace

std::optional<design> shrink_candidate(const design& d, std::size_t k, const std::string& failing_port) {
  auto list = mutations(d, failing_port);
  if (k >= list.size()) return std::nullopt;
  design x = d;
  if (!list[k].apply(x)) return d;
  remove_dead_code(x);
  if (!retype(x)) return d;
  return x;
}

}  // namespace genfuzz
