// The .net writer: SNNS 4.3's saveNet layout (shared/snns/FORMATS.md
// §2.6-§2.16), widths from global maxima, SNNS's wrapping and line-length
// checks included.
#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "formats/network_file.h"

namespace snns {
namespace {

constexpr int kMaxLine = 250;   // SNNS's MAX_LIN_LEN
constexpr int kBestLine = 132;  // SNNS's BEST_LINE_LEN, where link and unit lists wrap

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list copy;
  va_copy(copy, args);
  int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::string out(n > 0 ? static_cast<size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(out.data(), out.size() + 1, fmt, args);
  va_end(args);
  return out;
}

// "%-*s" and "%*s" for strings that may hold any byte.
std::string left(const std::string& s, int width) {
  return s.size() >= static_cast<size_t>(std::max(width, 0)) ? s : s + std::string(static_cast<size_t>(width) - s.size(), ' ');
}
std::string right(const std::string& s, int width) {
  return s.size() >= static_cast<size_t>(std::max(width, 0)) ? s : std::string(static_cast<size_t>(width) - s.size(), ' ') + s;
}

// SNNS builds repeated characters in a 180-byte buffer: 181 and more come out
// as 179.
std::string rep(char c, int n) {
  if (n - 1 >= 180) n = 179;
  return n > 0 ? std::string(static_cast<size_t>(n), c) : std::string();
}

int digits(long long v) {
  v = std::llabs(v);
  int d = 1;
  while ((v /= 10) != 0) ++d;
  return d;
}

int len(const std::string& s) { return static_cast<int>(s.size()); }

struct Limits {
  int site_name = 0, unit_name = 0, type_name = 0, site_func = 0;
  int act_func = 0, out_func = 0, def_act_func = 0, def_out_func = 0;
  int unit_no = 1, pos_no = 1, subnet_no = 1, layer_no = 1;
  bool subnet_info = false, layer_info = false;
};

Limits string_limits(const NetworkFile& net) {
  Limits l;
  for (const Unit& u : net.units) l.unit_name = std::max(l.unit_name, len(u.name));
  for (const SiteType& s : net.site_types) {
    l.site_name = std::max(l.site_name, len(s.name));
    l.site_func = std::max(l.site_func, len(s.function));
  }
  for (const UnitType& t : net.unit_types) l.type_name = std::max(l.type_name, len(t.name));
  for (const Unit& u : net.units) {
    if (u.out_func != net.defaults.out_func) l.out_func = std::max(l.out_func, len(u.out_func));
    if (u.act_func != net.defaults.act_func) l.act_func = std::max(l.act_func, len(u.act_func));
  }
  l.def_act_func = len(net.defaults.act_func);
  l.def_out_func = len(net.defaults.out_func);
  long long max_pos = 0, max_subnet = 0, max_layer = 0;
  bool neg_pos = false, neg_subnet = false;
  for (const Unit& u : net.units) {
    max_pos = std::max({max_pos, std::llabs(u.x), std::llabs(u.y)});
    if (u.x < 0 || u.y < 0) neg_pos = true;
    if (u.subnet < 0) neg_subnet = true;
    max_subnet = std::max(max_subnet, std::llabs(u.subnet));
    if (max_subnet != net.defaults.subnet) l.subnet_info = true;
    max_layer = std::max<long long>(max_layer, u.layer);
    if (max_layer != net.defaults.layer) l.layer_info = true;
  }
  l.pos_no = digits(max_pos) + (neg_pos ? 1 : 0);
  l.subnet_no = digits(max_subnet) + (neg_subnet ? 1 : 0);
  l.layer_no = digits(max_layer);
  l.unit_no = digits(static_cast<long long>(net.units.size()));
  return l;
}

class Writer {
 public:
  explicit Writer(const NetworkFile& net) : net_(net), l_(string_limits(net)) {}
  std::string run(const std::string& generated_at);

 private:
  [[noreturn]] void too_long(const char* table) const {
    throw NetworkSaveError(std::string("cannot save the net: rows of the ") + table +
                               " would be longer than 250 characters, which SNNS cannot write",
                           out_);
  }
  void header(const std::string& generated_at);
  void site_section();
  void type_section();
  void default_section();
  void unit_section();
  void connection_section();
  void links(const Unit& unit, const std::vector<Link>& list, int per_line, const std::string& blank);
  void subnet_section(bool layers);
  void time_delay_section();
  void translation_section();

  const NetworkFile& net_;
  Limits l_;
  std::string out_;
};

void Writer::header(const std::string& generated_at) {
  int links = 0;
  for (const Unit& u : net_.units) {
    links += static_cast<int>(u.links.size());
    for (const SiteLinks& s : u.site_links) links += static_cast<int>(s.links.size());
  }
  out_ += "SNNS network definition file V1.4-3D\ngenerated at " + generated_at + "\n\n";
  out_ += "network name : " + (net_.name ? *net_.name : std::string("UNTITLED")) + "\n";
  out_ += format("source files :\nno. of units : %d\nno. of connections : %d\nno. of unit types : %d\n"
                 "no. of site types : %d\n",
                 static_cast<int>(net_.units.size()), links, static_cast<int>(net_.unit_types.size()),
                 static_cast<int>(net_.site_types.size()));
  out_ += "\n\nlearning function : " + net_.learning_function + "\n";
  out_ += "update function   : " + net_.update_function + "\n";
  if (net_.learning_function == "PruningFeedForward") {
    out_ += "pruning function   : " + (net_.pruning_function.empty() ? "MagPruning" : net_.pruning_function) + "\n";
    out_ += "subordinate learning function   : " +
            (net_.subordinate_learning_function.empty() ? "Std_Backpropagation" : net_.subordinate_learning_function) +
            "\n";
  }
}

void Writer::site_section() {
  if (net_.site_types.empty()) return;
  if (l_.site_name + l_.site_func + 5 > kMaxLine) too_long("site definition section");
  int w = std::max(l_.site_name, 9);
  std::string dash = rep('-', w + 2) + "|" + rep('-', std::max(l_.site_func, 8) + 2) + "\n";
  out_ += "\n\nsite definition section :\n\n";
  out_ += " " + left("site name", w) + " | site function\n" + dash;
  for (const SiteType& s : net_.site_types) out_ += " " + left(s.name, w) + " | " + s.function + "\n";
  out_ += dash;
}

void Writer::type_section() {
  if (net_.unit_types.empty()) return;
  int act_len = l_.act_func == 0 ? l_.def_act_func : l_.act_func;
  int out_len = l_.out_func == 0 ? l_.def_out_func : l_.out_func;
  if (act_len + out_len + l_.site_name + l_.type_name + 11 > kMaxLine) too_long("type definition section");
  int wn = std::max(l_.type_name, 4), wa = std::max(act_len, 8), wo = std::max(out_len, 8);
  std::string blank = ",\n" + rep(' ', (wn + 2) + (wa + 3) + (wo + 3));
  std::string dash = rep('-', wn + 1) + "|" + rep('-', wa + 2) + "|" + rep('-', wo + 2) + "|" +
                     rep('-', std::max(l_.site_name, 5) + 2) + "\n";
  out_ += "\n\ntype definition section :\n\n";
  out_ += left("name", wn) + " | " + left("act func", wa) + " | " + left("out func", wo) + " |sites\n" + dash;
  for (const UnitType& t : net_.unit_types) {
    out_ += left(t.name, wn) + " | " + left(t.act_func, wa) + " | " + left(t.out_func, wo) + " |";
    for (size_t i = 0; i < t.sites.size(); ++i) out_ += (i > 0 ? blank : std::string()) + " " + t.sites[i];
    out_ += "\n";
  }
  out_ += dash;
}

void Writer::default_section() {
  int wsn = std::max(l_.subnet_no, 6), wl = std::max(l_.layer_no, 5);
  int wda = std::max(l_.def_act_func, 8), wdo = std::max(l_.def_out_func, 8);
  int width = 10 + 11 + 5;
  for (int add : {wsn + 3, wl + 3, wda + 3, wdo + 1}) {
    width += add;
    if (width > kMaxLine) too_long("unit default section");
  }
  std::string dash = rep('-', 9) + "|" + rep('-', 10) + "|----|" + rep('-', wsn + 2) + "|" + rep('-', wl + 2) + "|" +
                     rep('-', wda + 2) + "|" + rep('-', wdo + 1) + "\n";
  const UnitDefaults& d = net_.defaults;
  out_ += "\n\nunit default section :\n\n";
  out_ += "act      | bias     | st | " + left("subnet", wsn) + " | " + left("layer", wl) + " | " + left("act func", wda) +
          " | out func\n" + dash;
  out_ += format("%8.5f | %8.5f | %s  | %*d | %*d | ", static_cast<double>(d.act), static_cast<double>(d.bias),
                 role_code(d.role), wsn, d.subnet, wl, d.layer);
  out_ += left(d.act_func, wda) + " | " + left(d.out_func, wdo) + " \n" + dash;
}

void Writer::unit_section() {
  if (net_.units.empty()) return;
  int wno = std::max(l_.unit_no, 3), wt = std::max(l_.type_name, 8), wu = std::max(l_.unit_name, 8);
  int p = l_.pos_no, wp = std::max(3 * p + 2, 8), waf = std::max(l_.act_func, 8), wof = std::max(l_.out_func, 8);
  int wsi = std::max(l_.site_name, 5);
  int width = wno + 2;
  for (int add : {wt + 3, wu + 3, 11, 11, 5, wp + 3, waf + 3, wof + 3}) {
    width += add;
    if (width > kMaxLine) too_long("unit definition section");
  }
  std::string blank = ",\n" + rep(' ', width);
  width += wsi + 2;
  if (width + wsi > kMaxLine) too_long("unit definition section");
  std::string dash = rep('-', wno + 1) + "|" + rep('-', wt + 2) + "|" + rep('-', wu + 2) + "|" + rep('-', 10) + "|" +
                     rep('-', 10) + "|----|" + rep('-', wp + 2) + "|" + rep('-', waf + 2) + "|" + rep('-', wof + 2) + "|" +
                     rep('-', wsi + 2) + "\n";
  std::string pad = rep(' ', wp - (3 * p + 2));
  out_ += "\n\nunit definition section :\n\n";
  out_ += right("no.", wno) + " | " + left("typeName", wt) + " | " + left("unitName", wu) + " | act      | bias     | st | " +
          left("position", wp) + " | " + left("act func", waf) + " | " + left("out func", wof) + " | sites\n" + dash;
  int number = 1;
  for (const Unit& u : net_.units) {
    out_ += format("%*d | ", wno, number++) + left(u.type_name, wt) + " | " + left(u.name, wu) + " | " +
            format("%8.5f | %8.5f | %s  | %*d,%*d,%*d", static_cast<double>(u.act), static_cast<double>(u.bias),
                   role_code(u.role), p, u.x, p, u.y, p, u.z) +
            pad + " |";
    bool typed = !u.type_name.empty();
    bool own_act = u.act_func != net_.defaults.act_func, own_out = u.out_func != net_.defaults.out_func;
    if (typed || (!own_act && !own_out)) {
      out_ += "||";
    } else {
      out_ += " " + left(own_act ? u.act_func : std::string(), waf) + " | " + left(own_out ? u.out_func : std::string(), wof) +
              " | ";
    }
    if (!typed)
      for (size_t i = 0; i < u.sites.size(); ++i) out_ += (i > 0 ? blank : std::string()) + " " + u.sites[i];
    out_ += "\n";
  }
  out_ += dash;
}

void Writer::links(const Unit& unit, const std::vector<Link>& list, int per_line, const std::string& blank) {
  bool tacoma = unit.act_func == "Act_TACOMA";
  int d = l_.unit_no, i = 0;
  for (size_t k = 0; k < list.size(); ++k) {
    const Link& link = list[k];
    if (k > 0) out_ += ",";
    if (++i > per_line) {
      i = 1;
      out_ += blank;
    }
    if (tacoma && link.tacoma_a != 0.0f && link.tacoma_b != 0.0f)
      out_ += format(" %*d:%8.5f (%8.5f,%8.5f) ", d, link.source, static_cast<double>(link.weight),
                     static_cast<double>(link.tacoma_a), static_cast<double>(link.tacoma_b));
    else
      out_ += format(" %*d:%8.5f", d, link.source, static_cast<double>(link.weight));
  }
  out_ += "\n";
}

void Writer::connection_section() {
  bool any = false;
  for (const Unit& u : net_.units) {
    any = any || !u.links.empty();
    for (const SiteLinks& s : u.site_links) any = any || !s.links.empty();
  }
  if (!any) return;
  int d = l_.unit_no, wtg = std::max(d, 6), ws = std::max(l_.site_name, 4);
  int width = wtg + 2;
  if (width > kMaxLine) too_long("connection definition section");
  std::string indent = rep(' ', width);
  width += ws + 3;
  if (width > kMaxLine || width + d + 14 > kMaxLine) too_long("connection definition section");
  std::string blank = "\n" + rep(' ', width);
  int per_line = (kBestLine - width) / (d + 11);
  std::string dash = rep('-', wtg + 1) + "|" + rep('-', ws + 2) + "|" + rep('-', (d + 11) * per_line) + "\n";
  out_ += "\n\nconnection definition section :\n\n";
  out_ += right("target", wtg) + " | " + left("site", ws) + " | source:weight\n" + dash;
  int target = 1;
  for (const Unit& u : net_.units) {
    std::vector<std::string> sites = unit_site_order(net_, u);
    if (!sites.empty()) {
      bool second = false;
      for (const std::string& site : sites) {
        const SiteLinks* found = nullptr;
        for (const SiteLinks& s : u.site_links)
          if (s.site == site) found = &s;
        if (!found || found->links.empty()) continue;
        out_ += (second ? indent + " " : format("%*d", wtg, target) + " | ") + left(site, ws) + " |";
        links(u, found->links, per_line, blank);
        second = true;
      }
    } else if (!u.links.empty()) {
      out_ += format("%*d", wtg, target) + " | " + left(" ", ws) + " |";
      links(u, u.links, per_line, blank);
    }
    ++target;
  }
  out_ += dash;
}

void Writer::subnet_section(bool layers) {
  if (!(layers ? l_.layer_info : l_.subnet_info)) return;
  const char* word = layers ? "layer" : "subnet";
  int d = l_.unit_no;
  int wv = layers ? std::max(l_.layer_no, 5) : std::max(l_.subnet_no, 6);
  int width = wv + 1;
  int per_line = std::max((kBestLine - width - 1) / (d + 2), 1);
  std::string dash = "\n" + rep('-', width) + "|" + rep('-', (d + 2) * per_line);
  std::string blank = "\n" + rep(' ', width + 1);
  out_ += std::string("\n\n") + word + " definition section :\n\n";
  out_ += right(word, wv) + " | unitNo." + dash;
  int def = layers ? net_.defaults.layer : net_.defaults.subnet;
  auto value = [&](const Unit& u) { return layers ? static_cast<int>(u.layer) : u.subnet; };
  std::vector<bool> listed(net_.units.size(), false);
  for (size_t i = 0; i < net_.units.size(); ++i) {
    if (listed[i]) continue;
    int v = value(net_.units[i]);
    if (v == def) continue;
    out_ += "\n" + format("%*d | %*d", wv, v, d, static_cast<int>(i + 1));
    int count = 0;
    for (size_t k = i + 1; k < net_.units.size(); ++k) {
      if (value(net_.units[k]) != v) continue;
      listed[k] = true;
      out_ += ",";
      if (++count % per_line == 0) out_ += blank;
      out_ += format(" %*d", d, static_cast<int>(k + 1));
    }
  }
  out_ += dash + "\n";
}

void Writer::time_delay_section() {
  if (net_.learning_function != "TimeDelayBackprop" && net_.learning_function != "TDBP_McClelland") return;
  const char* dash = "-----|-----|-----|------|------|-------\n";
  out_ += "\n\ntime delay section :\n\n no. | LLN | LUN | Toff | Soff | Ctype\n";
  out_ += dash;
  int number = 1;
  for (const Unit& u : net_.units) {
    const TimeDelay& t = u.time_delay;
    out_ += format("%4d |%4d |%4d |%5d |%5d |%6d\n", number++, t.lln, t.lun, t.toff, t.soff, t.ctype);
  }
  out_ += dash;
}

void Writer::translation_section() {
  if (net_.translations.empty()) return;
  const char* dash = "---------|---------|---------\n";
  out_ += "\n\n3D translation section :\n\n delta x | delta y |    z    \n";
  out_ += dash;
  for (const Translation3D& t : net_.translations) out_ += format("%8d |%8d |%8d \n", t.dx, t.dy, t.z);
  out_ += dash;
  out_ += "\n";
}

std::string Writer::run(const std::string& generated_at) {
  if (net_.units.empty()) throw std::invalid_argument("cannot save the net: No Units defined");
  for (const Unit& u : net_.units) {
    auto check = [&](const std::vector<Link>& list) {
      for (const Link& link : list)
        if (link.source < 1 || static_cast<size_t>(link.source) > net_.units.size())
          throw std::invalid_argument("cannot save the net: a link comes from unit " + std::to_string(link.source) +
                                      ", which does not exist");
    };
    check(u.links);
    for (const SiteLinks& s : u.site_links) check(s.links);
  }
  header(generated_at);
  site_section();
  type_section();
  default_section();
  unit_section();
  connection_section();
  subnet_section(false);
  subnet_section(true);
  time_delay_section();
  translation_section();
  return out_;
}

}  // namespace

std::string write_network_file(const NetworkFile& net, const std::string& generated_at) {
  return Writer(net).run(generated_at);
}

}  // namespace snns
