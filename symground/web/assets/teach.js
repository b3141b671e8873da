// The teaching page: shows the session's state (GET api/state), sends answers (POST
// api/answer), undos (POST api/undo) and changes to earlier answers (POST api/change), binds
// the keys y, n, s and u. The server decides everything; the page only shows what it answers.
"use strict";

let state = null;
let busy = false;

const $ = (id) => document.getElementById(id);

async function call(path, body) {
  busy = true;
  setButtons();
  try {
    const options = body === undefined ? {} : {
      method: "POST", headers: { "Content-Type": "application/json" },
      body: JSON.stringify(body) };
    const response = await fetch(path, options);
    const data = await response.json().catch(() => ({ error: response.statusText }));
    if (response.ok) {
      $("status").textContent = "";
      show(data);
    } else {
      $("status").textContent = data.error || `error ${response.status}`;
      if (data.state || state) show(data.state || state);  // menus back to what is saved
    }
  } catch (e) {
    $("status").textContent = `the server does not answer (${e.message}); is it running?`;
    if (state) show(state);
  } finally {
    busy = false;
    setButtons();
  }
}

function setButtons() {
  const asking = state !== null && state.question !== null;
  for (const id of ["yes", "no", "skip"]) $(id).disabled = busy || !asking;
  $("undo").disabled = busy || state === null || state.records === 0;
}

function reply(answer) {
  if (busy || state === null || state.question === null) return;
  call("api/answer", { question: state.question.key, answer });
}

function undo() {
  if (busy || state === null || state.records === 0) return;
  call("api/undo", { records: state.records, revision: state.revision });
}

function change(record, answer) {
  if (busy || state === null) return;
  call("api/change", { record, question: state.history[record].key, answer,
    revision: state.revision });
}

function plural(n, word) {
  return `${n} ${word}${n === 1 ? "" : "s"}`;
}

function show(next) {
  state = next;
  document.title = `Teaching ${state.symbol}`;
  $("title").textContent = `Teaching ${state.symbol}`;
  $("progress").textContent =
    `${plural(state.answers, "answer")} so far (${state.yes} yes, ${state.no} no, ` +
    `${state.skipped} skipped); this sitting: ${state.sitting.asked} of ` +
    `${state.sitting.budget} questions`;
  const q = state.question;
  if (q) {
    $("question").textContent = q.text;
    $("atom").textContent = `Question ${q.number}: ${q.atom}`;
    $("objects").textContent = q.objects.join("; ");
    $("scene").hidden = false;
    $("scene").src = q.image;
    $("scene").alt = `the scene of question ${q.number}, ${q.objects.join(", ")} outlined`;
  } else {
    $("question").textContent = `Done: ${state.finished}.`;
    $("atom").textContent = `The symbol is saved in ${state.session}/symbol.json; ` +
      "Undo takes back the last answer. Stop the server with Ctrl-C.";
    $("objects").textContent = "";
    $("scene").hidden = true;
  }
  showLearning(state.learning);
  $("last").textContent = state.last ? `Last: ${state.last.atom}: ${state.last.answer}` : "";
  showHistory(state.history);
  setButtons();
}

function showHistory(records) {
  const list = $("history");
  const focused = document.activeElement ? document.activeElement.id : "";
  list.replaceChildren(...records.map((r, k) => {
    const item = document.createElement("li");
    const label = document.createElement("label");
    label.textContent = `scene ${r.scene}, ${r.atom}: `;
    const menu = document.createElement("select");
    menu.id = `record-${k}`;
    for (const answer of ["yes", "no", "skip"]) menu.add(new Option(answer, answer));
    menu.value = r.answer;
    menu.addEventListener("change", () => change(k, menu.value));
    label.append(menu);
    item.append(label);
    if (r.image) {
      const link = document.createElement("a");
      link.href = r.image;
      link.target = "_blank";
      link.textContent = "picture";
      item.append(" ", link);
    }
    return item;
  }));
  // the list is drawn anew: a menu that had the focus keeps it (else the page's keys would
  // answer the current question)
  if (focused.startsWith("record-") && $(focused)) $(focused).focus();
  $("export").hidden = records.length === 0;
}

function showLearning(rows) {
  const now = rows[rows.length - 1];
  const before = rows.length > 1 ? rows[rows.length - 2] : null;
  $("uncertainty").textContent =
    `Uncertainty on the pool: ${now.uncertainty.toFixed(3)} bits per grounding` +
    (before ? ` (before the last answer: ${before.uncertainty.toFixed(3)})` : "") +
    "; 1 is a coin toss, 0 is sure.";
  $("rate").textContent = now.rate === null ? "" :
    `Classified as the geometric oracle does: ${(100 * now.rate).toFixed(1)}% of the pool ` +
    `(before any answer the robot says no to everything, which scores ` +
    `${(100 * rows[0].rate).toFixed(1)}%: the share of the pool the oracle calls no).`;
  drawChart(rows);
}

function drawChart(rows) {
  const svg = $("chart");
  const w = 320, h = 160, left = 28, bottom = 20, top = 8, right = 8;
  const n = Math.max(rows.length - 1, 1);
  const x = (k) => left + (w - left - right) * k / n;
  const y = (v) => top + (h - top - bottom) * (1 - v);
  const line = (key) => rows.filter((r) => r[key] !== null)
    .map((r) => `${x(r.answers).toFixed(1)},${y(r[key]).toFixed(1)}`).join(" ");
  const parts = [
    `<line x1="${left}" y1="${y(0)}" x2="${w - right}" y2="${y(0)}" stroke="#999"/>`,
    `<line x1="${left}" y1="${y(0)}" x2="${left}" y2="${y(1)}" stroke="#999"/>`,
    `<text x="2" y="${y(1) + 4}">1</text><text x="2" y="${y(0) + 4}">0</text>`,
    `<text x="${left}" y="${h - 4}">answers: 0</text>`,
    `<text x="${w - right - 40}" y="${h - 4}">${rows.length - 1}</text>`,
    `<polyline class="uncertainty" points="${line("uncertainty")}"/>`];
  if (rows[0].rate !== null) parts.push(`<polyline class="rate" points="${line("rate")}"/>`);
  svg.innerHTML = parts.join("");
  $("legend").textContent = rows[0].rate === null ? "solid: uncertainty (bits)" :
    "solid: uncertainty (bits); dashed: share of the pool classified as the oracle does";
}

document.addEventListener("keydown", (event) => {
  if (event.ctrlKey || event.metaKey || event.altKey || event.repeat) return;
  if (event.target.closest("select")) return;  // a menu of an earlier answer takes its keys
  const actions = { y: () => reply("yes"), n: () => reply("no"), s: () => reply("skip"),
    u: undo };
  const action = actions[event.key.toLowerCase()];
  if (action) {
    event.preventDefault();
    action();
  }
});

$("yes").addEventListener("click", () => reply("yes"));
$("no").addEventListener("click", () => reply("no"));
$("skip").addEventListener("click", () => reply("skip"));
$("undo").addEventListener("click", undo);
call("api/state");
