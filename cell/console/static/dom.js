// Small DOM and formatting helpers shared by the views.

const ESCAPES = { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" };

export function esc(value) {
  return String(value ?? "").replace(/[&<>"']/g, (c) => ESCAPES[c]);
}

export function $(id) {
  return document.getElementById(id);
}

export function text(id, value) {
  const node = $(id);
  const next = value === null || value === undefined || value === "" ? "–" : String(value);
  if (node.textContent !== next) node.textContent = next;
}

export function clock(ts) {
  if (!ts) return "–";
  return new Date(ts * 1000).toLocaleTimeString([], { hour12: false });
}

// A device timestamp: a wall-clock time to the millisecond, or seconds on the device's own
// clock (the emulated cell counts from its start).
export function stamp(ts) {
  if (ts === null || ts === undefined || Number.isNaN(ts)) return "–";
  if (ts < 1e9) return `${ts.toFixed(3)} s`;
  const d = new Date(ts * 1000);
  return `${d.toLocaleTimeString([], { hour12: false })}.${String(d.getMilliseconds()).padStart(3, "0")}`;
}

export function seconds(s) {
  if (s === null || s === undefined) return "–";
  return s < 10 ? `${s.toFixed(2)} s` : `${s.toFixed(1)} s`;
}

export function num(values, digits = 1) {
  return (values || []).map((v) => Number(v).toFixed(digits)).join(", ");
}

const shown = new Map();

// Replace a view's markup only when it changed: no DOM churn, no re-announced live regions.
export function html(id, markup) {
  if (shown.get(id) === markup) return;
  $(id).innerHTML = markup;
  shown.set(id, markup);
}
