#include "tools/report/html_common.h"

#include <cstdio>
#include <vector>

namespace invd {

namespace {

const char* kStyle = R"CSS(
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.2em 2em; color: #222; background: #fff; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { margin-top: 1.6em; border-bottom: 1px solid #ddd; }
h3 { margin: 0.2em 0; } .meta { color: #666; }
table { border-collapse: collapse; margin: 0.4em 0; font-size: 13px; }
.tablewrap { overflow-x: auto; max-width: 100%; }
th, td { padding: 3px 8px; border-bottom: 1px solid #eee; text-align: right; white-space: nowrap; }
th:first-child, td:first-child, td.text, th.text { text-align: left; }
table.sortable th { cursor: pointer; user-select: none; background: #f3f3f3; position: sticky; top: 0; }
table.sortable th[aria-sort=ascending]::after { content: " \25B2"; }
table.sortable th[aria-sort=descending]::after { content: " \25BC"; }
tr.failed td { background: #fdecec; } tr.unsuccessful td:first-child { border-left: 3px solid #e0a030; }
.cards { display: flex; flex-wrap: wrap; gap: 8px; }
.card { border: 1px solid #ddd; border-radius: 6px; padding: 6px 12px; min-width: 7em; }
.card b { display: block; font-size: 1.3em; } .card span { color: #666; font-size: 0.85em; }
.controls { margin: 0.5em 0; } .controls input[type=search] { width: 22em; padding: 3px; }
section.run { border: 1px solid #ddd; border-radius: 6px; padding: 8px 12px; margin: 12px 0; }
section.run.failed { border-color: #e99; background: #fffafa; }
.media { display: flex; flex-wrap: wrap; gap: 12px; align-items: flex-start; }
figure { margin: 0; } figcaption { color: #666; font-size: 0.85em; }
img.bev { width: 320px; height: 320px; border: 1px solid #ccc; background: #262626; }
video { max-width: 440px; border: 1px solid #ccc; background: #000; }
.plots { display: flex; flex-direction: column; gap: 4px; }
.error { color: #b00; font-weight: 600; white-space: pre-wrap; }
.marker { display: inline-block; width: 0.8em; height: 0.8em; border-radius: 50%; margin: 0 3px 0 10px;
  border: 2px solid #222; vertical-align: -1px; }
.pair { display: flex; gap: 12px; } .good { color: #080; } .bad { color: #b00; }
pre#selftest { display: none; }
)CSS";

const char* kScript = R"JS(
(function () {
  'use strict';
  function cellValue(row, col, num) {
    var c = row.cells[col], v = c.getAttribute('data-v');
    if (v === null) v = c.textContent.trim();
    if (!num) return v.toLowerCase();
    if (v === '') return null;
    var x = parseFloat(v);
    return isNaN(x) ? null : x;
  }
  function sortTable(table, col, dir) {
    var head = table.tHead.rows[0], th = head.cells[col];
    var num = th.getAttribute('data-type') === 'num', body = table.tBodies[0];
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (a, b) {
      var x = cellValue(a, col, num), y = cellValue(b, col, num);
      if (x === y) return 0;
      if (x === null) return 1;  // unknown last either way
      if (y === null) return -1;
      return (x < y ? -1 : 1) * dir;
    });
    rows.forEach(function (r) { body.appendChild(r); });
    Array.prototype.forEach.call(head.cells, function (h) { h.removeAttribute('aria-sort'); });
    th.setAttribute('aria-sort', dir > 0 ? 'ascending' : 'descending');
  }
  function filterTable(table) {
    var box = document.querySelector('input[data-filter="' + table.id + '"]');
    var only = document.querySelector('input[data-unsuccessful="' + table.id + '"]');
    var words = box ? box.value.toLowerCase().split(/\s+/).filter(Boolean) : [];
    var rows = table.tBodies[0].rows, shown = 0;
    Array.prototype.forEach.call(rows, function (r) {
      var text = r.textContent.toLowerCase();
      var ok = words.every(function (w) { return text.indexOf(w) >= 0; }) &&
               (!only || !only.checked || r.classList.contains('unsuccessful'));
      r.style.display = ok ? '' : 'none';
      if (ok) shown++;
    });
    var count = document.getElementById(table.id + '-count');
    if (count) count.textContent = shown + ' of ' + rows.length + ' shown';
  }
  document.querySelectorAll('table.sortable').forEach(function (table) {
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (th, col) {
      th.addEventListener('click', function () {
        sortTable(table, col, th.getAttribute('aria-sort') === 'ascending' ? -1 : 1);
      });
    });
    document.querySelectorAll('input[data-filter="' + table.id + '"], input[data-unsuccessful="' +
                              table.id + '"]').forEach(function (input) {
      input.addEventListener('input', function () { filterTable(table); });
      input.addEventListener('change', function () { filterTable(table); });
    });
    filterTable(table);
  });
  // #selftest: sort by driving score both ways and report the orders, images and videos as
  // JSON in <pre id="selftest"> (read by the browser test through --dump-dom).
  function selftest() {
    var table = document.querySelector('table.sortable[data-selftest]');
    var out = {rows: 0, images: [], videos: []};
    if (table) {
      var keys = function () {
        return Array.prototype.map.call(table.tBodies[0].rows, function (r) { return r.getAttribute('data-key'); });
      };
      var head = table.tHead.rows[0], col = -1;
      Array.prototype.forEach.call(head.cells, function (h, i) { if (h.getAttribute('data-key') === 'driving_score') col = i; });
      var values = function () {
        return Array.prototype.map.call(table.tBodies[0].rows, function (r) { return cellValue(r, col, true); });
      };
      out.rows = table.tBodies[0].rows.length;
      out.initial = keys();
      if (col >= 0) {
        sortTable(table, col, 1); out.asc = keys(); out.asc_values = values();
        sortTable(table, col, -1); out.desc = keys(); out.desc_values = values();
      }
    }
    Array.prototype.forEach.call(document.images, function (i) {
      out.images.push({src: i.getAttribute('src'), loaded: i.complete && i.naturalWidth > 0, width: i.naturalWidth});
    });
    document.querySelectorAll('video').forEach(function (v) {
      out.videos.push({src: v.getAttribute('src'), ready_state: v.readyState,
                       error: v.error ? v.error.code : 0, duration: isFinite(v.duration) ? v.duration : -1});
    });
    document.getElementById('selftest').textContent = JSON.stringify(out);
  }
  if (location.hash === '#selftest') {
    var tries = 0;
    var wait = function () {
      var pending = Array.prototype.some.call(document.querySelectorAll('video'), function (v) {
        return v.readyState < 1 && !v.error;
      });
      if (pending && ++tries < 100) { setTimeout(wait, 100); return; }
      selftest();
    };
    if (document.readyState === 'complete') wait(); else window.addEventListener('load', wait);
  }
})();
)JS";

struct MarkerKind {
  const char *type, *label, *css;
};
const std::vector<MarkerKind>& markerKinds() {
  static const std::vector<MarkerKind> kinds{{"collision", "collision", "#eb2828"},
                                             {"off_road", "off-road", "#ffa500"},
                                             {"red_light", "red light", "#dc3cc8"},
                                             {"wrong_way", "wrong way", "#e6e600"},
                                             {"route_deviation", "route deviation", "#20c0a0"}};
  return kinds;
}

}  // namespace

std::string htmlPageStart(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         htmlEscape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
}

std::string htmlPageEnd() {
  return std::string("<pre id=\"selftest\"></pre>\n<script>") + kScript +
         "</script>\n</body>\n</html>\n";
}

std::string htmlFigure(const nlohmann::json& v) {
  if (v.is_null()) return "–";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v.get<double>());
    return buf;
  }
  return htmlEscape(v.is_string() ? v.get<std::string>() : v.dump());
}

std::string sortValue(const nlohmann::json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v.get<double>());
    return buf;
  }
  return "";
}

std::string scrubPaths(const std::string& text) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const bool starts =
        text[i] == '/' &&
        (i == 0 || std::string(" \t\n'\"(=:,[").find(text[i - 1]) != std::string::npos);
    if (!starts) {
      out += text[i++];
      continue;
    }
    size_t end = i;
    while (end < text.size() && std::string(" \t\n'\")],;").find(text[end]) == std::string::npos)
      ++end;
    std::string token = text.substr(i, end - i);
    // "file.yaml:12:" keeps its line number; the path part is what is cut.
    const size_t colon = token.find(':');
    const std::string path = token.substr(0, colon);
    const std::string rest = colon == std::string::npos ? "" : token.substr(colon);
    if (path.find('/', 1) != std::string::npos) {
      std::string name = path.substr(path.find_last_of('/') + 1);
      out += (name.empty() ? std::string("…") : name) + rest;
    } else {
      out += token;
    }
    i = end;
  }
  return out;
}

std::string markerCss(const std::string& type) {
  for (const auto& k : markerKinds())
    if (type == k.type) return k.css;
  return "#c8c8c8";
}

std::string markerLabel(const std::string& type) {
  for (const auto& k : markerKinds())
    if (type == k.type) return k.label;
  return type;
}

std::string markerLegend() {
  std::string s =
      "<span class=\"legend\"><span class=\"marker\" style=\"background:#1eaaff\">"
      "</span>driven path<span class=\"marker\" style=\"background:#50c850\"></span>"
      "start<span class=\"marker\" style=\"background:#fff\"></span>end<span class=\"marker\" "
      "style=\"background:#a08cdc\"></span>planned route";
  for (const auto& k : markerKinds())
    s += "<span class=\"marker\" style=\"background:" + std::string(k.css) + "\"></span>" + k.label;
  return s + "</span>";
}

}  // namespace invd
