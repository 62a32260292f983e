// adjust serve: the pairing page.  The photo stays in this browser; the server turns the page's state
// into the problem file (TOML) and solves it with the reader and solver of `adjust solve`.
"use strict";

const TOKEN = new URLSearchParams(location.search).get("token") || "";
const $ = (id) => document.getElementById(id);
const SVG = "http://www.w3.org/2000/svg";

const state = {
  title: "", sigma0: 1.0, frame: "lonlat",
  photo: {id: "photo1", station: "station", camera: "projective", focal: null, u0: null, v0: null, sigma: 2.0,
          size: null, horizon: null, exif: null},
  features: [],                // lines drawn on the photo shown, to monoplot: {id, pick: [[col, row], …]}
  others: [],                  // the session's other photos (docs/usage.md: several photos, one station or more)
  landmarks: [],
};
let config = {tiles: null, attribution: "", max_photo: 50 * 1024 * 1024};
let mode = "photo";            // "photo": the next click is a landmark's vertical; "map": its map position; "horizon"
let horizonClicks = [];
let history = [];
let future = [];               // states undone, for redo
let view = {zoom: 1, x: 0, y: 0};   // the photo's zoom (1: fitted to its panel) and pan [screen px]
let lastPointer = null;        // the last pointer position over the photo panel (client px), the zoom's centre
let lastPick = null;           // the landmark whose photo point the arrow keys nudge
const MAX_ZOOM = 64;
const LABELLED_CANDIDATES = 200;   // a layer of at most this many candidates shows their names on the map           // at most 64 screen px per fitted px: below 0.1 photo px for a 12-Mpx photo
let levelled = {};             // id → u from the server (levelled on the horizon)
let solved = null;             // the last solve's response
let map = null, landmarkLayer = null, resultLayer = null, candidateLayers = [], scanLayer = null, exifLayer = null;

// ------------------------------------------------------------------ server
async function api(path, body) {
  const response = await fetch(path, {method: "POST", headers: {"Content-Type": "application/json",
                                                                 "X-Adjust-Token": TOKEN},
                                       body: JSON.stringify(body)});
  const media = response.headers.get("Content-Type") || "";
  if (!media.startsWith("application/json") || !response.ok) {
    let message = `HTTP ${response.status}`;
    try { message = (await response.json()).error || message; } catch (e) { /* not JSON */ }
    if (response.ok) return {response, text: await response.text()};
    throw new Error(message);
  }
  return response.json();
}

function status(text, kind) {
  const box = $("status");
  box.textContent = text;
  box.className = kind || "";
}

// ------------------------------------------------------------------- state
function snapshot() {
  history.push(JSON.stringify(state));
  if (history.length > 500) history.shift();
  future = [];
}

function travel(from, to, word) {
  // undo (history → future) and redo (future → history): the state moves one step, the other way recorded
  if (!from.length) { status(`nothing to ${word}`); return; }
  to.push(JSON.stringify(state));
  const shown = state.photo.id;
  Object.assign(state, JSON.parse(from.pop()));
  solved = null;
  writeControls();                            // the controls, the photo list: of the state now
  if (state.photo.id !== shown) showPhotoImage();
  setMode(pendingLandmark() ? "map" : "photo");
  refresh();
  status(word === "undo" ? "undone (redo: Ctrl+Shift+Z)" : "redone");
}

function undo() {
  if (mode === "horizon" && horizonClicks.length) { horizonClicks = []; setMode("photo"); drawPhoto(); return; }
  travel(history, future, "undo");
}

function redo() { travel(future, history, "redo"); }

function nextId() {
  const used = new Set(state.landmarks.map((l) => l.id));
  for (let n = 0; ; n++) {
    let id = "", k = n;
    do { id = String.fromCharCode(65 + (k % 26)) + id; k = Math.floor(k / 26) - 1; } while (k >= 0);
    if (!used.has(id)) return id;
  }
}

function pendingLandmark() {
  return state.landmarks.find((l) => l.map === null && l.pick !== null) || null;
}

function setMode(m) {
  mode = m;
  $("level").classList.toggle("active", m === "horizon");
  const p = pendingLandmark();
  if (m === "map" && p) status(`${p.id}: now click its position on the map (or a candidate of a layer)`);
  else if (m === "horizon") status("click two points of the horizon on the photo");
}

function numberOrNull(text) {
  const v = parseFloat(text);
  return Number.isFinite(v) ? v : null;
}

function showCamera() {
  const framed = state.photo.camera === "frame";
  $("calibration").hidden = state.photo.camera === "projective";
  $("v0-label").hidden = !framed;
  document.body.classList.toggle("framed", framed);
  $("level").disabled = framed;                   // a frame photo's model has its roll: no levelling
}

function readControls() {
  state.title = $("title").value;
  state.photo.camera = $("camera").value;
  state.photo.focal = numberOrNull($("focal").value);
  state.photo.u0 = numberOrNull($("u0").value);
  state.photo.v0 = numberOrNull($("v0").value);
  state.photo.sigma = numberOrNull($("sigma-u").value) || 1.0;
  state.photo.station = $("station").value.trim() || "station";
  showCamera();
}

function writeControls() {
  $("title").value = state.title || "";
  $("frame").value = state.frame;
  $("camera").value = state.photo.camera;
  $("focal").value = state.photo.focal ?? "";
  $("u0").value = state.photo.u0 ?? "";
  $("v0").value = state.photo.v0 ?? "";
  $("sigma-u").value = state.photo.sigma;
  $("station").value = state.photo.station;
  $("use-exif").checked = !!state.photo.exif;
  showCamera();
  showExif();
  fillPhotoSelect();
}

// ----------------------------------------------------------------- photos
// One photo is shown; the session's others wait in state.others.  A landmark's click and u (v) are on the
// photo shown; its values on the others are kept under landmark.photos[id].  Switching swaps them.
let placing = null;            // the landmark the next click on the photo places (a landmark of another photo)

function fillPhotoSelect() {
  const select = $("photo-select");
  select.replaceChildren();
  for (const p of [state.photo, ...state.others]) select.add(new Option(`${p.id} (${p.station})`, p.id));
  select.value = state.photo.id;
  select.hidden = state.others.length === 0;
}

function stash(l, id) {            // the landmark's values on the photo shown, kept under its id
  l.photos = l.photos || {};
  if (l.pick !== null || l.u !== null) l.photos[id] = {pick: l.pick, u: l.u ?? null, v: l.v ?? null};
  else delete l.photos[id];
}

async function switchPhoto(id) {
  if (id === state.photo.id) return;
  const next = state.others.find((p) => p.id === id);
  if (!next) return;
  snapshot();
  const current = state.photo;
  for (const l of state.landmarks) {
    stash(l, current.id);
    const values = (l.photos || {})[id] || {pick: null, u: null, v: null};
    l.pick = values.pick; l.u = values.u; l.v = values.v;
    delete l.photos[id];
  }
  state.others = state.others.filter((p) => p !== next).concat([current]);
  state.photo = next;
  solved = null;
  placing = null;
  await showPhotoImage();
  writeControls();
  fillPhotoSelect();
  setMode("photo");
  refresh();
  status(`photo ${id} (station ${next.station}): click a landmark on it, or "place" in a landmark's row first`);
}

function addPhoto() {
  snapshot();
  const used = new Set([state.photo.id, ...state.others.map((p) => p.id)]);
  let n = 2;
  while (used.has(`photo${n}`)) n++;
  const fresh = {id: `photo${n}`, station: state.photo.station, station_name: state.photo.station_name || "",
                 camera: state.photo.camera, focal: null, u0: null, v0: null, sigma: state.photo.sigma, size: null,
                 horizon: null, exif: null};
  state.others.push(fresh);
  switchPhoto(fresh.id).then(() => status(`photo ${fresh.id} added to station ${fresh.station}: choose its image ` +
                                          "(photo…), then place the landmarks on it"));
}

async function showPhotoImage() {
  const img = $("photo");
  const blob = state.photo.size ? await photoStore("get") : null;
  view = {zoom: 1, x: 0, y: 0};
  photoExif = state.photo.exif?.info || null;
  if (!blob) { img.removeAttribute("src"); img.classList.remove("loaded"); $("photo-hint").hidden = false; applyView(); return; }
  await new Promise((resolve) => {
    img.onload = () => { img.classList.add("loaded"); $("photo-hint").hidden = true; resolve(); };
    img.onerror = () => resolve();
    img.src = URL.createObjectURL(blob);
  });
  applyView();
}

// ------------------------------------------------------------------- EXIF
// The photo's first MiB goes to the server, which reads its EXIF as adjust exif does; the page keeps what it
// says, and the problem names the photo (exif = "…"): it is then read as adjust solve reads it beside the photo.
let photoExif = null;          // the EXIF of the photo open on the page (whether the problem uses it or not)

async function readExif(file) {
  const head = base64Of(await file.slice(0, 1024 * 1024).arrayBuffer());
  try {
    return (await api("/api/photo", {name: file.name, head})).exif;
  } catch (e) { status(e.message, "error"); return null; }
}

function exifText(info) {
  if (!info) return "";
  const parts = [`EXIF of ${info.path}: ${info.width} × ${info.height} px`];
  parts.push(info.principal_distance ? `c = ${info.principal_distance.toFixed(1)} ± ${info.principal_distance_sigma.toFixed(1)} px`
                                     : "no focal length (a projective camera)");
  if (info.lat !== null && info.lon !== null)
    parts.push(`GPS ${info.lat.toFixed(6)}, ${info.lon.toFixed(6)}${info.gps_sigma_m ? ` ± ${info.gps_sigma_m.toFixed(0)} m` : ""}`);
  if (info.image_direction_deg !== null)
    parts.push(`direction ${info.image_direction_deg.toFixed(1)}° ${info.image_direction_ref || ""}`.trim());
  return parts.join("; ");
}

function showExif() {
  const line = $("exif-line"), info = state.photo.exif?.info || photoExif;
  line.textContent = exifText(info) + (state.photo.exif ? (state.photo.exif.info ? " — used by the problem (exif = \"" +
    state.photo.exif.name + "\")" : "") : info ? " — not used (tick EXIF)" : "");
  if (state.photo.exif && !state.photo.exif.info) line.textContent = `the problem names the photo ${state.photo.exif.name}: choose it (photo…)`;
  line.hidden = !line.textContent;
}

function useExif(on) {
  snapshot();
  const name = state.photo.exif?.name || photoExif?.path;
  state.photo.exif = on && photoExif ? {name, info: photoExif} : null;
  if (on && !photoExif) status("open the photo first: its EXIF is read from it", "error");
  solved = null;
  writeControls();
  refresh();
}

// ------------------------------------------------------------------- photo
function openPhoto(file) {
  if (!file) return;
  if (!file.type.startsWith("image/")) { status(`${file.name}: not an image`, "error"); return; }
  if (file.size > config.max_photo) {
    status(`${file.name}: ${(file.size / 1e6).toFixed(1)} MB; at most ${config.max_photo / 1e6} MB`, "error");
    return;
  }
  const img = $("photo");
  img.onload = () => {
    // naturalWidth/Height are those of the image as displayed upright (image-orientation: from-image)
    snapshot();
    state.photo.size = [img.naturalWidth, img.naturalHeight];
    view = {zoom: 1, x: 0, y: 0};
    photoStore("put", file);
    img.classList.add("loaded");
    $("photo-hint").hidden = true;
    refresh();
    applyView();
    status(`${file.name}: ${img.naturalWidth} × ${img.naturalHeight} px; click a landmark's ` +
           `${state.photo.camera === "frame" ? "point" : "vertical"} (wheel or + − to zoom, drag to pan)`);
    readExif(file).then((info) => {
      photoExif = info;
      if (info && state.photo.exif) {            // the problem names a photo: this one is it
        state.photo.exif = {name: state.photo.exif.name, info};
        solved = null;
        refresh();
      }
      showExif();
      drawExif();
      const nothing = !state.landmarks.some((l) => l.map) && !candidateLayers.length;
      if (info && info.lat !== null && info.lon !== null && state.frame === "lonlat" && nothing)
        map.setView(L.latLng(info.lat, info.lon), 15);         // open on where the photo says it was taken
    });
  };
  img.onerror = () => status(`${file.name}: the browser cannot read this image`, "error");
  if (img.src) URL.revokeObjectURL(img.src);
  img.src = URL.createObjectURL(file);
}

// The photo zooms about the pointer (wheel, + and −; 0 fits it again) and pans by dragging; a click that did not
// drag picks a point.  The transform is on #photo-wrap, so the overlay zooms with the photo, and a click's
// full-resolution pixel follows from the image's box on the screen (photoPoint).
function applyView() {
  const wrap = $("photo-wrap");
  wrap.style.transform = `translate(${view.x}px, ${view.y}px) scale(${view.zoom})`;
  const img = $("photo");
  const info = $("zoom-info");
  if (state.photo.size && img.clientWidth) {
    const perPixel = img.clientWidth * view.zoom / state.photo.size[0];     // screen px per photo px
    info.textContent = `zoom ${view.zoom.toFixed(view.zoom < 10 ? 1 : 0)}×: 1 photo px = ${perPixel.toFixed(2)} screen px`;
    info.hidden = false;
  } else info.hidden = true;
  drawPhoto();
}

function zoomAt(clientX, clientY, factor) {
  const panel = $("photo-panel").getBoundingClientRect();
  const zoom = Math.min(Math.max(view.zoom * factor, 1), MAX_ZOOM);
  const px = clientX - panel.left, py = clientY - panel.top;        // the point under the pointer stays put
  view.x = px - (px - view.x) * zoom / view.zoom;
  view.y = py - (py - view.y) * zoom / view.zoom;
  view.zoom = zoom;
  if (zoom === 1) view = {zoom: 1, x: 0, y: 0};
  applyView();
}

function zoomCentre() {
  if (lastPointer) return lastPointer;
  const panel = $("photo-panel").getBoundingClientRect();
  return [panel.left + panel.width / 2, panel.top + panel.height / 2];
}

let drag = null;               // {x, y, view, moved} while the mouse button is down on the photo
function onPhotoDown(event) {
  if (event.button !== 0 || !state.photo.size) return;
  drag = {x: event.clientX, y: event.clientY, vx: view.x, vy: view.y, moved: false};
}

function onPhotoMove(event) {
  lastPointer = [event.clientX, event.clientY];
  if (!drag) return;
  const dx = event.clientX - drag.x, dy = event.clientY - drag.y;
  if (!drag.moved && Math.hypot(dx, dy) < 4) return;
  drag.moved = true;
  view.x = drag.vx + dx;
  view.y = drag.vy + dy;
  applyView();
}

function onPhotoUp() {
  if (drag && drag.moved) setTimeout(() => { drag = null; }, 0);   // the click that ends a drag picks nothing
  else drag = null;
}

function nudge(dx, dy) {
  // the last picked point moves by (dx, dy) photo px: the arrow keys, 0.1 px (Shift: 1 px)
  const l = state.landmarks.find((x) => x.id === lastPick);
  if (!l || !l.pick) { status("click a point on the photo first; the arrow keys then move it"); return; }
  snapshot();
  const round = (v) => Math.round(v * 100) / 100;
  l.pick = [round(l.pick[0] + dx), round(l.pick[1] + dy)];
  solved = null;
  refresh();
  status(`${l.id} at column ${l.pick[0]}, row ${l.pick[1]} (arrow keys: 0.1 px, with Shift 1 px)`);
}

function photoPoint(event) {
  // full-resolution pixel coordinates (column, row) of a click on the reduced display
  const img = $("photo"), rect = img.getBoundingClientRect();
  const round = (v) => Math.round(v * 100) / 100;
  return [round((event.clientX - rect.left) * img.naturalWidth / rect.width),
          round((event.clientY - rect.top) * img.naturalHeight / rect.height)];
}

function onPhotoClick(event) {
  if (!state.photo.size || (drag && drag.moved)) return;
  const point = photoPoint(event);
  if (mode === "draw") {                      // a vertex of the line being drawn
    snapshot();
    state.features = state.features || [];
    let line = state.features[state.features.length - 1];
    if (!line || line.done) { line = {id: `F${state.features.length + 1}`, pick: [], done: false}; state.features.push(line); }
    line.pick.push(point);
    refresh();
    status(`${line.id}: ${line.pick.length} vertex(es); click the next, Enter ends the line`);
    return;
  }
  if (mode === "horizon") {
    horizonClicks.push(point);
    if (horizonClicks.length === 2) {
      snapshot();
      state.photo.horizon = horizonClicks;
      horizonClicks = [];
      setMode(pendingLandmark() ? "map" : "photo");
      refresh();
      status("horizon set: u is measured in the levelled photo");
    } else drawPhoto();
    return;
  }
  const pending = pendingLandmark();
  snapshot();
  const placed = placing && state.landmarks.find((l) => l.id === placing);
  if (placed) {                               // a landmark of the session placed on the photo shown
    placed.pick = point;
    placed.u = placed.v = null;
    placing = null;
    lastPick = placed.id;
    solved = null;
    setMode(pendingLandmark() ? "map" : "photo");
    refresh();
    status(`${placed.id} placed on photo ${state.photo.id}`, "ok");
    return;
  }
  if (pending) pending.pick = point;          // a second click before the map moves the pending vertical
  else state.landmarks.push({id: nextId(), name: "", map: null, sigma: numberOrNull($("sigma-map").value) || 1.0,
                             pick: point, u: null});
  lastPick = (pending || state.landmarks[state.landmarks.length - 1]).id;
  setMode("map");
  refresh();
}

function tiltedVertical(u, size, tiltDeg) {
  // the vertical (perpendicular to the horizon) whose abscissa in the levelled photo is u (adjust.output.pick)
  const t = tiltDeg * Math.PI / 180, cx = size[0] / 2, cy = size[1] / 2, h = Math.hypot(size[0], size[1]);
  const px = cx + (u - cx) * Math.cos(t), py = cy + (u - cx) * Math.sin(t);
  return [px + h * Math.sin(t), py - h * Math.cos(t), px - h * Math.sin(t), py + h * Math.cos(t)];
}

function svgLine(svg, coords, cls) {
  const line = document.createElementNS(SVG, "line");
  ["x1", "y1", "x2", "y2"].forEach((k, i) => line.setAttribute(k, coords[i]));
  line.setAttribute("class", cls);
  svg.appendChild(line);
}

function svgText(svg, x, y, text) {
  const label = document.createElementNS(SVG, "text");
  label.setAttribute("x", x);
  label.setAttribute("y", y);
  label.textContent = text;
  svg.appendChild(label);
}

function currentTilt() {
  const h = state.photo.horizon;
  if (!h) return 0;
  let [[x1, y1], [x2, y2]] = h;
  if (x2 < x1) [x1, y1, x2, y2] = [x2, y2, x1, y1];
  return Math.atan2(y2 - y1, x2 - x1) * 180 / Math.PI;
}

function drawPhoto() {
  const svg = $("overlay"), img = $("photo");
  svg.replaceChildren();
  const size = state.photo.size;
  if (!size) return;
  svg.setAttribute("viewBox", `0 0 ${size[0]} ${size[1]}`);
  svg.setAttribute("width", img.clientWidth);
  svg.setAttribute("height", img.clientHeight);
  const scale = size[0] / Math.max(img.clientWidth * view.zoom, 1);    // photo px per screen px
  svg.style.fontSize = `${16 * scale}px`;
  const tilt = currentTilt();
  const framed = state.photo.camera === "frame";
  const cross = (x, y, cls) => {
    const arm = 12 * scale;
    svgLine(svg, [x - arm, y, x + arm, y], cls);
    svgLine(svg, [x, y - arm, x, y + arm], cls);
  };
  for (const l of state.landmarks) {
    if (!l.pick) continue;
    const u = levelled[l.id] ?? l.pick[0];
    if (framed) cross(l.pick[0], l.pick[1], l.map === null ? "cross pending" : "cross");
    else svgLine(svg, tiltedVertical(u, size, tilt), l.map === null ? "pick pending" : "pick");
    const mark = document.createElementNS(SVG, "circle");            // where the click landed, 3 screen px
    mark.setAttribute("cx", l.pick[0]);
    mark.setAttribute("cy", l.pick[1]);
    mark.setAttribute("r", 3 * scale);
    mark.setAttribute("class", "mark");
    svg.appendChild(mark);
    svgText(svg, l.pick[0] + 4 * scale, Math.max(l.pick[1], 20 * scale), l.id);
  }
  for (const line of state.features || []) {
    for (let i = 1; i < line.pick.length; i++)
      svgLine(svg, [...line.pick[i - 1], ...line.pick[i]], "drawn");
    for (const [x, y] of line.pick) cross(x, y, "cross drawn");
    if (line.pick.length) svgText(svg, line.pick[0][0] + 4 * scale, line.pick[0][1] - 6 * scale, line.id);
  }
  const h = state.photo.horizon || (horizonClicks.length ? [horizonClicks[0], horizonClicks[0]] : null);
  if (h) svgLine(svg, [h[0][0], h[0][1], h[1][0], h[1][1]], "horizon");
  if (solved && framed) {                        // the adjusted (u, v) of each landmark: a red cross
    const adjusted = {};
    for (const row of solved.image) (adjusted[row.id] ||= {})[row.axis] = row.u_adjusted;
    for (const [id, a] of Object.entries(adjusted)) {
      if (a.u === undefined || a.v === undefined) continue;
      cross(a.u, size[1] - a.v, "cross predicted");
      svgText(svg, a.u + 4 * scale, size[1] - a.v + 24 * scale, `${id} adjusted`);
    }
  } else if (solved) {
    for (const row of solved.image.filter((r) => r.axis === "u")) {
      const c = tiltedVertical(row.u_adjusted, size, solved.tilt_deg);
      svgLine(svg, c, "predicted");
      const l = state.landmarks.find((x) => x.id === row.id);
      const y = l && l.pick ? l.pick[1] + 24 * scale : size[1] - 10 * scale;
      svgText(svg, Math.min(Math.max(row.u_adjusted, 0), size[0]) + 4 * scale, y,
              `v ${Math.abs(row.residual) < 0.005 ? "0.00" : (row.residual > 0 ? "+" : "") + row.residual.toFixed(2)}`);
    }
  }
}

// --------------------------------------------------------------------- map
function makeMap() {
  if (map) map.remove();
  candidateLayers = [];
  scanLayer = null;
  const plane = state.frame === "plane";
  map = L.map("map", plane ? {crs: L.CRS.Simple, minZoom: -12, maxZoom: 8, zoomSnap: 0.25}
                           : {minZoom: 1, maxZoom: 19});
  if (plane) map.setView([0, 0], -3);
  else {
    map.setView([20, 0], 2);                   // the world, until a layer, a photo's GPS or a problem says where
    showBasemap();
  }
  L.control.scale({imperial: false}).addTo(map);
  map.on("click", (e) => setMapPosition(toMap(e.latlng)));
  landmarkLayer = L.layerGroup().addTo(map);
  resultLayer = L.layerGroup().addTo(map);
  exifLayer = L.layerGroup().addTo(map);
  drawExif();
  window.adjustMap = map;
}

// The basemaps adjust serve was given (--tiles, the first the default) and none; the scanned map is an overlay.
let tileLayer = null;
function basemaps() {
  return config.basemaps || (config.tiles ? [{name: "tiles", url: config.tiles, attribution: config.attribution}] : []);
}

function fillBasemaps() {
  const select = $("basemap");
  select.replaceChildren();
  for (const [i, b] of basemaps().entries()) select.add(new Option(b.name, String(i)));
  select.add(new Option("none", "none"));
  select.value = basemaps().length ? "0" : "none";
}

function showBasemap() {
  if (tileLayer) { tileLayer.remove(); tileLayer = null; }
  const chosen = basemaps()[Number($("basemap").value)];
  if (!map || state.frame !== "lonlat" || !chosen) return;
  // a tile server (OpenStreetMap's) wants a Referer; the page's origin alone, never its URL (the token)
  tileLayer = L.tileLayer(chosen.url, {maxZoom: 19, attribution: chosen.attribution,
                                       referrerPolicy: "strict-origin-when-cross-origin"}).addTo(map);
  tileLayer.bringToBack();
}

function toMap(latlng) {       // [x, y] or [lon, lat]: Leaflet's lng is x (L.CRS.Simple) or lon
  const round = (v) => Math.round(v * 1e9) / 1e9;
  return [round(latlng.lng), round(latlng.lat)];
}

function toLatLng(position) {
  return L.latLng(position[1], position[0]);
}

function setMapPosition(position, name) {
  const pending = pendingLandmark();
  if (mode !== "map" || !pending) {
    if (name !== undefined) status(`${name}: click the landmark's vertical on the photo first`);
    return;
  }
  snapshot();
  pending.map = position;
  delete pending.map_crs;                  // placed on the map: the file's own coordinates no longer hold
  if (name) pending.name = name;
  setMode("photo");
  refresh();
  applyDem(true);
  status(`${pending.id} paired${name ? ` with ${name}` : ""}; click the next landmark's vertical`);
}

// A tooltip's content as a text node: Leaflet puts a string in as HTML, and names come from the user's files.
function textLabel(text) {
  const span = document.createElement("span");
  span.textContent = text;
  return span;
}

function drawLandmarks() {
  landmarkLayer.clearLayers();
  for (const l of state.landmarks) {
    if (!l.map) continue;
    L.circleMarker(toLatLng(l.map), {radius: 5, color: "#0b3d91", weight: 2, fillOpacity: 0.6})
      .bindTooltip(textLabel(l.id), {permanent: true, direction: "right", className: "lm-label"}).addTo(landmarkLayer);
  }
}

// the EXIF's GPS (a square with its σ as a circle) and the direction it says, 3 km long (lon/lat maps only)
function drawExif() {
  if (!exifLayer) return;
  exifLayer.clearLayers();
  const info = state.photo.exif?.info || photoExif;
  if (!info || info.lat === null || info.lon === null || state.frame !== "lonlat") return;
  const at = L.latLng(info.lat, info.lon);
  if (info.gps_sigma_m) L.circle(at, {radius: info.gps_sigma_m, color: "#bf8700", weight: 1, fill: false}).addTo(exifLayer);
  L.circleMarker(at, {radius: 5, color: "#bf8700", fillOpacity: 0.9, className: "exif-gps"})
    .bindTooltip(textLabel("EXIF GPS"), {direction: "top"}).addTo(exifLayer);
  if (info.image_direction_deg !== null) {
    const b = info.image_direction_deg * Math.PI / 180, d = 3000 / 6371000;     // 3 km on the sphere
    const lat1 = info.lat * Math.PI / 180, lon1 = info.lon * Math.PI / 180;
    const lat2 = Math.asin(Math.sin(lat1) * Math.cos(d) + Math.cos(lat1) * Math.sin(d) * Math.cos(b));
    const lon2 = lon1 + Math.atan2(Math.sin(b) * Math.sin(d) * Math.cos(lat1), Math.cos(d) - Math.sin(lat1) * Math.sin(lat2));
    L.polyline([at, L.latLng(lat2 * 180 / Math.PI, lon2 * 180 / Math.PI)],
               {color: "#bf8700", weight: 2, dashArray: "8 5", className: "exif-direction"})
      .bindTooltip(textLabel(`EXIF direction ${info.image_direction_deg.toFixed(1)}° ${info.image_direction_ref || ""}`))
      .addTo(exifLayer);
  }
}

function drawResult() {
  resultLayer.clearLayers();
  if (!solved) return;
  const styles = {
    ray: {color: "#57606a", weight: 1},
    ellipse: (p) => ({color: p.covariance === "a priori" ? "#cf222e" : "#8250df", weight: 2, fill: false,
                      dashArray: p.kind === "ellipse_1sigma" ? null : "6 4"}),
  };
  L.geoJSON(solved.features, {
    coordsToLatLng: (c) => L.latLng(c[1], c[0]),
    style: (f) => (f.properties.kind.startsWith("ellipse_") ? styles.ellipse(f.properties) : styles.ray),
    filter: (f) => f.properties.kind !== "landmark" && f.properties.kind !== "view",
    pointToLayer: (f, latlng) => L.circleMarker(latlng, {radius: 6, color: "#cf222e", fillOpacity: 1})
      .bindTooltip(textLabel(f.properties.id), {permanent: true, direction: "left"}),
  }).addTo(resultLayer);
}

function fitAll() {
  const bounds = L.latLngBounds([]);
  const add = (layer) => {
    if (layer.getBounds) bounds.extend(layer.getBounds());
    else if (layer.getLatLng) bounds.extend(layer.getLatLng());
    else if (layer.eachLayer) layer.eachLayer(add);
  };
  [landmarkLayer, resultLayer, ...candidateLayers].forEach(add);
  if (bounds.isValid()) map.fitBounds(bounds.pad(0.15));
}

async function loadLayer(file) {
  const text = await file.text();
  try {
    const layer = await api("/api/layer", {name: file.name, text, frame: state.frame, crs: $("layer-crs").value});
    const group = L.featureGroup();
    if (layer.geojson) {
      L.geoJSON(layer.geojson, {coordsToLatLng: (c) => L.latLng(c[1], c[0]), style: {color: "#2da44e", weight: 1},
                                pointToLayer: () => null, interactive: false}).addTo(group);
    }
    const labelled = layer.candidates.length <= LABELLED_CANDIDATES;       // names shown, not only on hover
    for (const c of layer.candidates) {
      L.circleMarker(toLatLng(c.map), {radius: 7, color: "#2da44e", weight: 2, fillOpacity: 0.25,
                                       className: "candidate"})
        .bindTooltip(textLabel(c.name), labelled ? {permanent: true, direction: "right", className: "candidate-label"} : {})
        .on("click", (e) => { L.DomEvent.stop(e); setMapPosition(c.map, c.name); })
        .addTo(group);
    }
    group.addTo(map);
    candidateLayers.push(group);
    fitAll();
    status(`${file.name}: ${layer.kind}, ${layer.candidates.length} candidate landmark(s)`, "ok");
  } catch (e) { status(e.message, "error"); }
}

// A DEM the user chooses gives the landmarks without a height theirs (bilinear, σ SRTM's unless typed), as
// dem = … gives a problem file's; it stays in this page (each new landmark on the map takes its height too).
let demFile = null;

function base64Of(buffer) {
  const bytes = new Uint8Array(buffer);
  let binary = "";
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary);
}

async function applyDem(quiet) {
  if (!demFile) return;
  const wanting = state.landmarks.filter((l) => l.map && (l.z === null || l.z === undefined));
  if (!wanting.length && quiet) return;
  try {
    const out = await api("/api/dem", {name: demFile.name, data: demFile.data, frame: state.frame,
                                       landmarks: wanting.map((l) => ({id: l.id, map: l.map}))});
    const got = wanting.filter((l) => out.heights[l.id] !== null && out.heights[l.id] !== undefined);
    if (got.length) {
      snapshot();
      for (const l of got) { l.z = Math.round(out.heights[l.id] * 100) / 100; l.sigma_z = l.sigma_z ?? Math.round(out.sigma_m * 100) / 100; }
      solved = null;
      refresh();
    }
    const off = wanting.length - got.length;
    status(`${out.name} (${out.size[0]} × ${out.size[1]} px, ${out.crs}): heights of ${got.length} landmark(s), ` +
           `σ ${out.sigma_m.toFixed(1)} m` + (off ? `; ${off} outside it or on a void` : ""), off ? "" : "ok");
  } catch (e) { status(e.message, "error"); }
}

async function loadDem(file) {
  demFile = {name: file.name, data: base64Of(await file.arrayBuffer())};
  await applyDem(false);
}

function endLine() {
  const line = (state.features || [])[state.features.length - 1];
  if (line && !line.done) { snapshot(); line.done = true; refresh(); status(`${line.id} drawn: ${line.pick.length} vertices`); }
}

function toggleDraw() {
  if (mode === "draw") { endLine(); setMode("photo"); $("draw").classList.remove("active"); return; }
  if (state.photo.camera !== "frame") { status("a line is placed on the ground from a frame photo (camera: frame)", "error"); return; }
  setMode("draw");
  $("draw").classList.add("active");
  status("click the vertices of a line on the photo; Enter ends it");
}

let monoplotLayer = null;
async function monoplotLines() {
  const height = state.photo.size ? state.photo.size[1] : null;
  const lines = (state.features || []).filter((f) => f.pick.length);
  if (!lines.length || height === null) { status("draw a line on the photo first (draw line)", "error"); return; }
  if (!demFile) { status("choose the DEM the lines are placed on (DEM…)", "error"); return; }
  const features = {type: "FeatureCollection", image_size: state.photo.size, features: lines.map((f) => ({
    type: "Feature", properties: {id: f.id},
    geometry: f.pick.length === 1 ? {type: "Point", coordinates: [f.pick[0][0], height - f.pick[0][1]]}
                                  : {type: "LineString", coordinates: f.pick.map(([c, r]) => [c, height - r])}}))};
  status("monoplotting…");
  try {
    const out = await api("/api/monoplot", {page: state, dem: demFile, features,
                                            sigma_dem_m: numberOrNull($("sigma-dem").value)});
    if (monoplotLayer) monoplotLayer.remove();
    monoplotLayer = L.geoJSON(out.geojson, {
      coordsToLatLng: (c) => L.latLng(c[1], c[0]),
      style: (f) => f.properties.kind === "vertex_ellipse"
        ? {color: f.properties.status === "ground" ? "#d07000" : "#c00000", weight: 1.5, fill: false,
           dashArray: f.properties.status === "ground" ? null : "5 4", className: "monoplot-ellipse"}
        : f.properties.kind === "footprint" ? {color: "#4060a0", weight: 1, fillOpacity: 0.05, className: "monoplot-footprint"}
        : {color: "#000", weight: 2.5, className: "monoplot-feature"},
      pointToLayer: (f, latlng) => L.circleMarker(latlng, {radius: 3, color: "#000", className: "monoplot-vertex"}),
    }).addTo(map);
    window.adjustMonoplot = out;
    document.body.dataset.monoplotted = "yes";
    $("summary").textContent = out.summary;
    const placed = out.geojson.features.filter((f) => f.properties.kind === "feature");
    const lengths = placed.filter((f) => f.properties.length_m !== undefined && f.properties.length_m !== null)
      .map((f) => `${f.properties.id} ${f.properties.length_m.toFixed(1)} ± ${f.properties.sigma_length_m.toFixed(1)} m`);
    const bounds = L.geoJSON(placed, {coordsToLatLng: (c) => L.latLng(c[1], c[0])}).getBounds();
    if (bounds.isValid()) map.fitBounds(bounds.pad(0.2));
    status(`monoplotted ${lines.length} line(s)` + (lengths.length ? `: ${lengths.join(", ")}` : "") +
           (out.caveats.length ? ` — ${out.caveats[0]}` : ""), out.caveats.length ? "" : "ok");
  } catch (e) { status(e.message, "error"); }
}

async function goTo(text) {
  try {
    const at = await api("/api/position", {text});
    if (state.frame !== "lonlat") { status("a position in lon/lat needs the lon/lat map (map: lon/lat)", "error"); return; }
    map.setView(L.latLng(at.lat, at.lon), Math.max(map.getZoom(), 16));
    const pending = pendingLandmark();
    if (pending && mode === "map") setMapPosition([at.lon, at.lat]);
    else status(`lat ${at.lat.toFixed(6)}°, lon ${at.lon.toFixed(6)}°`, "ok");
  } catch (e) { status(e.message, "error"); }
}

async function loadScan(files) {
  // a scanned map and its world file (A, D, B, E, C, F: pixel size and the centre of the top-left pixel)
  const list = Array.from(files);
  const image = list.find((f) => f.type.startsWith("image/"));
  const world = list.find((f) => /\.(wld|[a-z]{2}w|[a-z]{3}w)$/i.test(f.name));
  if (!image || !world) { status("choose the scanned image and its world file (.pgw, .jgw, .tfw, .wld) together", "error"); return; }
  const v = (await world.text()).trim().split(/\s+/).map(Number);
  if (v.length !== 6 || !v.every(Number.isFinite)) { status(`${world.name}: a world file has six numbers`, "error"); return; }
  const [a, d, b, e, c, f] = v;
  if (d !== 0 || b !== 0) { status(`${world.name}: rotated world files are not supported (B, D must be 0)`, "error"); return; }
  const url = URL.createObjectURL(image);
  const probe = new Image();
  probe.onload = () => {
    const left = c - a / 2, top = f - e / 2, right = left + a * probe.naturalWidth, bottom = top + e * probe.naturalHeight;
    if (scanLayer) scanLayer.remove();
    scanLayer = L.imageOverlay(url, [[Math.min(top, bottom), Math.min(left, right)],
                                     [Math.max(top, bottom), Math.max(left, right)]], {opacity: 0.8}).addTo(map);
    scanLayer.bringToBack();
    map.fitBounds(scanLayer.getBounds());
    status(`${image.name}: placed by ${world.name}`, "ok");
  };
  probe.src = url;
}

// ------------------------------------------------------------------- table
function drawTable() {
  const body = $("landmarks").querySelector("tbody");
  body.replaceChildren();
  const residuals = {};
  if (solved) for (const row of solved.image) residuals[row.axis === "v" ? `${row.id}:v` : row.id] = row;
  state.landmarks.forEach((l) => {
    const tr = document.createElement("tr");
    tr.dataset.id = l.id;
    if (l.map === null) tr.className = "pending";
    const u = l.pick ? (levelled[l.id] ?? l.pick[0]) : l.u;
    const height = state.photo.size ? state.photo.size[1] : null;
    const v = l.pick ? (height === null ? "" : Math.round((height - l.pick[1]) * 1000) / 1000) : l.v;
    const cells = [
      ["id", l.id, "narrow"], ["name", l.name, ""], ["u", u ?? "", "narrow"], ["v", v ?? "", "narrow framed"],
      ["x", l.map ? l.map[0] : "", ""], ["y", l.map ? l.map[1] : "", ""], ["sigma", l.sigma, "narrow"],
      ["z", l.z ?? "", "narrow framed"], ["sigma_z", l.sigma_z ?? "", "narrow framed"]];
    for (const [key, value, cls] of cells) {
      const td = document.createElement("td"), input = document.createElement("input");
      input.value = value;
      input.className = cls;
      input.name = key;
      if (cls.includes("framed")) td.className = "framed";
      input.addEventListener("change", () => editCell(l.id, key, input.value));
      td.appendChild(input);
      tr.appendChild(td);
    }
    const r = residuals[l.id];
    const shown = (row) => (Math.abs(row.residual) < 5e-4 ? "0.000" : row.residual.toFixed(3));
    const rv = residuals[`${l.id}:v`];
    const res = r ? shown(r) + (rv ? ` / ${shown(rv)}` : "") : "";
    for (const text of [res, r && r.w !== null ? r.w.toFixed(2) + (rv && rv.w !== null ? ` / ${rv.w.toFixed(2)}` : "") : ""]) {
      const td = document.createElement("td");
      td.textContent = text;
      td.className = "result";
      tr.appendChild(td);
    }
    const where = document.createElement("td"), place = document.createElement("button");
    place.textContent = "place";
    place.className = "place";
    place.title = `the next click on photo ${state.photo.id} places ${l.id}`;
    place.addEventListener("click", () => { placing = l.id; status(`click ${l.id} on photo ${state.photo.id}`); });
    where.appendChild(place);
    const others = Object.keys(l.photos || {});
    if (others.length) where.appendChild(document.createTextNode(` also on ${others.join(", ")}`));
    tr.appendChild(where);
    const td = document.createElement("td"), remove = document.createElement("button");
    remove.textContent = "×";
    remove.title = "remove this landmark";
    remove.addEventListener("click", () => { snapshot(); state.landmarks = state.landmarks.filter((x) => x !== l);
                                             setMode(pendingLandmark() ? "map" : "photo"); refresh(); });
    td.appendChild(remove);
    tr.appendChild(td);
    body.appendChild(tr);
  });
}

function editCell(id, key, value) {
  const l = state.landmarks.find((x) => x.id === id);
  if (!l) return;
  snapshot();
  if (key === "id" || key === "name") l[key] = value.trim();
  else if (key === "u" || key === "v") {                                // a typed u or v replaces the click
    if (l.pick) { l.u = levelled[l.id] ?? l.pick[0]; l.v = state.photo.size ? state.photo.size[1] - l.pick[1] : null; }
    l[key] = numberOrNull(value);
    l.pick = null;
  }
  else if (key === "z" || key === "sigma_z") l[key] = numberOrNull(value);
  else if (key === "sigma") l.sigma = numberOrNull(value) || l.sigma;
  else {
    delete l.map_crs;                      // typed anew: the file's own coordinates no longer hold
    const v = numberOrNull(value), other = l.map ? l.map[key === "x" ? 1 : 0] : null;
    l.map = v === null ? null : (key === "x" ? [v, other ?? 0] : [other ?? 0, v]);
  }
  solved = null;
  setMode(pendingLandmark() ? "map" : "photo");
  refresh();
}

// ----------------------------------------------------------------- session
// Every change is saved in this browser: the page's state and the photo's view in localStorage, the photo
// itself (a Blob: megabytes) in IndexedDB.  A reload restores them; "new" starts afresh.
const SESSION_KEY = "adjust-serve-session";
const KEPT_STEPS = 100;        // undo and redo steps a reload keeps

function photoStore(action, blob, key = state.photo.id) {
  return new Promise((resolve) => {
    let request;
    try { request = indexedDB.open("adjust-serve", 1); } catch (e) { resolve(null); return; }
    request.onupgradeneeded = () => request.result.createObjectStore("photos");
    request.onerror = () => resolve(null);
    request.onsuccess = () => {
      const db = request.result;
      const store = db.transaction("photos", action === "get" ? "readonly" : "readwrite").objectStore("photos");
      const op = action === "get" ? store.get(key) : action === "put" ? store.put(blob, key) : store.clear();
      op.onsuccess = () => { resolve(op.result ?? null); db.close(); };
      op.onerror = () => { resolve(null); db.close(); };
    };
  });
}

function saveSession() {
  try {
    localStorage.setItem(SESSION_KEY, JSON.stringify({state, view, lastPick, saved: new Date().toISOString(),
                                                      history: history.slice(-KEPT_STEPS), future: future.slice(-KEPT_STEPS)}));
  } catch (e) { status("this browser keeps no session (storage full or refused): export the problem to keep it", "error"); }
}

async function restoreSession() {
  let saved = null;
  try { saved = JSON.parse(localStorage.getItem(SESSION_KEY) || "null"); } catch (e) { saved = null; }
  if (!saved || !saved.state) return false;
  Object.assign(state, saved.state);
  lastPick = saved.lastPick || null;
  history = Array.isArray(saved.history) ? saved.history : [];
  future = Array.isArray(saved.future) ? saved.future : [];
  const blob = await photoStore("get");
  if (blob && state.photo.size) {
    await new Promise((resolve) => {
      const img = $("photo");
      img.onload = () => { img.classList.add("loaded"); $("photo-hint").hidden = true; resolve(); };
      img.onerror = () => resolve();
      img.src = URL.createObjectURL(blob);
    });
    view = saved.view || view;
  }
  writeControls();
  makeMap();
  setMode(pendingLandmark() ? "map" : "photo");
  await refresh();
  fitAll();
  applyView();
  status(`restored the session of ${saved.saved.replace("T", " ").slice(0, 19)} UTC: ${state.landmarks.length} ` +
         `landmark(s)${blob ? "" : state.photo.size ? "; choose the photo again" : ""} ("new" starts afresh)`, "ok");
  return true;
}

async function newSession() {
  snapshot();
  localStorage.removeItem(SESSION_KEY);
  await photoStore("clear");
  location.reload();
}

// ------------------------------------------------------------- round trips
let refreshToken = 0;
function drawSurvey() {
  // the survey sections the problem file brought: shown as they are, one line per section and observation count
  const list = $("survey");
  list.replaceChildren();
  for (const [section, entries] of Object.entries(state.survey || {})) {
    const item = document.createElement("li");
    const count = Array.isArray(entries) ? entries.length : 0;
    item.textContent = `${section}: ${count} entr${count === 1 ? "y" : "ies"} — ` +
      (Array.isArray(entries) ? entries.slice(0, 3).map((e) => JSON.stringify(e)).join("; ") : "") +
      (count > 3 ? "; …" : "");
    list.appendChild(item);
  }
  $("survey-box").hidden = list.children.length === 0;
}

async function refresh() {
  saveSession();
  drawSurvey();
  drawTable();
  drawPhoto();
  drawLandmarks();
  drawResult();
  const mine = ++refreshToken;
  if (!state.landmarks.length) { $("toml").textContent = ""; return; }
  try {
    const out = await api("/api/problem", state);
    if (mine !== refreshToken) return;
    levelled = out.u;
    $("toml").textContent = out.toml + (out.error ? `\n# not solvable yet: ${out.error}\n` : "");
    drawTable();
    drawPhoto();
  } catch (e) { if (mine === refreshToken) $("toml").textContent = e.message; }
}

async function solve() {
  readControls();
  status("solving…");
  try {
    solved = await api("/api/solve", state);
    $("summary").textContent = solved.summary;
    showCaveats(solved.result.answer.stations);
    refresh();
    fitAll();
    const st = Object.entries(solved.result.stations)[0];
    const warn = solved.warnings.length ? `; ${solved.warnings.length} warning(s) in the report` : "";
    const answer = solved.result.answer.stations[st[0]];
    const where = state.frame === "lonlat" && answer && answer.lat_deg !== undefined
      ? `lat ${answer.lat_deg.toFixed(6)}°, lon ${answer.lon_deg.toFixed(6)}°`     // the answer's, in lon/lat
      : `x ${st[1].xy[0].toFixed(3)}, y ${st[1].xy[1].toFixed(3)} m`;
    const region = answer && answer.ellipse ? `; ${Math.round(answer.confidence * 100)}% region ` +
      `${answer.ellipse.semi_major_m.toFixed(1)} m × ${answer.ellipse.semi_minor_m.toFixed(1)} m` : "";
    status(`solved: station ${st[0]} at ${where}${region}${warn}`, "ok");
    window.adjustSolved = solved;
    document.body.dataset.solved = "yes";
  } catch (e) {
    solved = null;
    showCaveats({});
    refresh();
    status(e.message, "error");
  }
}

// the answer's caveats first, one item each (text, never markup); hidden when there are none
function showCaveats(stations) {
  const list = $("caveats");
  list.replaceChildren();
  const many = Object.keys(stations).length > 1;
  for (const [id, answer] of Object.entries(stations)) {
    for (const caveat of answer.caveats || []) {
      const item = document.createElement("li");
      item.textContent = (many ? `${id}: ` : "") + caveat;
      list.appendChild(item);
    }
  }
  list.hidden = list.children.length === 0;
}

// A session file holds everything a reload restores — the page's state, the photo's view, the undo steps and
// the photo itself (as a data URL) — so that the work moves to another browser or machine.
const SESSION_FORMAT = "adjust-serve-session";

function download(blob, name) {
  const link = document.createElement("a");
  link.href = URL.createObjectURL(blob);
  link.download = name;
  link.click();
}

async function exportSession() {
  const photos = {};
  for (const p of [state.photo, ...state.others]) {
    const blob = await photoStore("get", null, p.id);
    if (blob) photos[p.id] = {type: blob.type, data: await new Promise((resolve) => {
      const reader = new FileReader();
      reader.onload = () => resolve(reader.result);
      reader.readAsDataURL(blob);
    })};
  }
  const session = {format: SESSION_FORMAT, version: 1, saved: new Date().toISOString(), state, view, lastPick,
                   history: history.slice(-KEPT_STEPS), future: future.slice(-KEPT_STEPS), photos,
                   photo: photos[state.photo.id] || null};
  download(new Blob([JSON.stringify(session)], {type: "application/json"}), "page.session.json");
  status("exported page.session.json: the page, the photo and the undo steps (problem… reads it back)", "ok");
}

async function loadSession(session, name) {
  if (session.version !== 1 || typeof session.state !== "object") throw new Error(`${name}: not a session of this page`);
  const decode = (photo) => {     // a data URL, decoded here (the page's connect-src allows no data: fetch)
    const [head, data] = String(photo.data).split(",", 2);
    if (!/^data:[^;]*;base64$/.test(head || "") || !data) throw new Error(`${name}: a photo is no data URL`);
    const binary = atob(data), bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
    return new Blob([bytes], {type: photo.type || "image/jpeg"});
  };
  const photos = session.photos || (session.photo ? {[session.state.photo.id]: session.photo} : {});
  await photoStore("clear");
  for (const [id, photo] of Object.entries(photos)) await photoStore("put", decode(photo), id);
  const blob = photos[session.state.photo.id];
  localStorage.setItem(SESSION_KEY, JSON.stringify({...session, format: undefined, photo: undefined, photos: undefined}));
  await restoreSession();
  status(`${name}: the session of ${String(session.saved).replace("T", " ").slice(0, 19)} UTC restored: ` +
         `${state.landmarks.length} landmark(s)${blob ? ", the photo" : ""}`, "ok");
}

async function exportFile() {
  readControls();
  const kind = $("export-kind").value;
  if (kind === "session") { await exportSession(); return; }
  try {
    const response = await fetch(`/api/export/${kind}`, {method: "POST", body: JSON.stringify(state),
      headers: {"Content-Type": "application/json", "X-Adjust-Token": TOKEN}});
    if (!response.ok) throw new Error((await response.json()).error);
    const name = /filename="([^"]+)"/.exec(response.headers.get("Content-Disposition") || "")?.[1] || "adjust";
    download(await response.blob(), name);
    status(`exported ${name}`, "ok");
  } catch (e) { status(e.message, "error"); }
}

async function loadProblem(file) {
  try {
    const text = await file.text();
    if (file.name.endsWith(".json") && text.includes(SESSION_FORMAT)) {
      let session = null;
      try { session = JSON.parse(text); } catch (e) { session = null; }
      if (session && session.format === SESSION_FORMAT) { await loadSession(session, file.name); return; }
    }
    const out = await api("/api/load", {name: file.name, text});
    snapshot();
    const size = state.photo.size;
    Object.assign(state, out.page);
    state.photo.size = size;
    const named = state.photo.exif;
    if (named && photoExif && photoExif.path === named.name) named.info = photoExif;     // that photo is open
    solved = null;
    writeControls();
    makeMap();
    setMode("photo");
    await refresh();
    fitAll();
    const ask = named && !named.info ? `; choose the photo ${named.name} (its EXIF is read from it)` : "";
    status(`${file.name}: ${state.landmarks.length} landmark(s) loaded; their ` +
           `${state.photo.camera === "frame" ? "u, v" : "u"} come from the file${ask}`, ask ? "" : "ok");
  } catch (e) { status(e.message, "error"); }
}

// ------------------------------------------------------------------ wiring
async function start() {
  try {
    const response = await fetch("/api/config", {headers: {"X-Adjust-Token": TOKEN}});
    config = await response.json();
  } catch (e) { status("cannot reach adjust serve", "error"); }
  fillBasemaps();
  writeControls();
  makeMap();
  $("basemap").addEventListener("change", showBasemap);
  $("photo-select").addEventListener("change", (e) => switchPhoto(e.target.value));
  $("add-photo").addEventListener("click", addPhoto);
  $("photo").addEventListener("click", onPhotoClick);
  const panel = $("photo-panel");
  panel.addEventListener("wheel", (e) => {
    if (!state.photo.size) return;
    e.preventDefault();
    zoomAt(e.clientX, e.clientY, Math.pow(2, -e.deltaY / 300));
  }, {passive: false});
  panel.addEventListener("mousedown", onPhotoDown);
  window.addEventListener("mousemove", onPhotoMove);
  window.addEventListener("mouseup", onPhotoUp);
  panel.addEventListener("mouseleave", () => { lastPointer = null; });
  $("photo").addEventListener("dragstart", (e) => e.preventDefault());
  $("photo-file").addEventListener("change", (e) => openPhoto(e.target.files[0]));
  const wrap = $("photo-panel");
  wrap.addEventListener("dragover", (e) => { e.preventDefault(); $("photo-wrap").classList.add("dragging"); });
  wrap.addEventListener("dragleave", () => $("photo-wrap").classList.remove("dragging"));
  wrap.addEventListener("drop", (e) => { e.preventDefault(); $("photo-wrap").classList.remove("dragging");
                                         openPhoto(e.dataTransfer.files[0]); });
  $("level").addEventListener("click", () => { horizonClicks = []; setMode(mode === "horizon" ? "photo" : "horizon"); });
  $("layer-file").addEventListener("change", (e) => { if (e.target.files[0]) loadLayer(e.target.files[0]); e.target.value = ""; });
  $("scan-files").addEventListener("change", (e) => { loadScan(e.target.files); e.target.value = ""; });
  $("problem-file").addEventListener("change", (e) => { if (e.target.files[0]) loadProblem(e.target.files[0]); e.target.value = ""; });
  $("dem-file").addEventListener("change", (e) => { if (e.target.files[0]) loadDem(e.target.files[0]); e.target.value = ""; });
  $("goto").addEventListener("keydown", (e) => { if (e.key === "Enter") { e.preventDefault(); goTo($("goto").value); } });
  $("undo").addEventListener("click", undo);
  $("redo").addEventListener("click", redo);
  $("new").addEventListener("click", newSession);
  $("solve").addEventListener("click", solve);
  $("draw").addEventListener("click", toggleDraw);
  $("monoplot").addEventListener("click", monoplotLines);
  $("export").addEventListener("click", exportFile);
  $("frame").addEventListener("change", () => { snapshot(); state.frame = $("frame").value; solved = null; makeMap(); refresh(); });
  $("use-exif").addEventListener("change", (e) => useExif(e.target.checked));
  for (const id of ["title", "station", "camera", "focal", "u0", "v0", "sigma-u"]) {
    $(id).addEventListener("change", () => { snapshot(); readControls(); fillPhotoSelect(); solved = null; refresh(); });
  }
  document.addEventListener("keydown", (e) => {
    const key = e.key.toLowerCase();
    if (key === "enter" && mode === "draw" && e.target.tagName !== "INPUT") { e.preventDefault(); endLine(); return; }
    if (e.target.tagName === "INPUT" || (e.target.tagName === "SELECT" && key.startsWith("arrow"))) return;
    if ((e.ctrlKey || e.metaKey) && (key === "y" || (key === "z" && e.shiftKey))) { e.preventDefault(); redo(); return; }
    if ((e.ctrlKey || e.metaKey) && key === "z") { e.preventDefault(); undo(); return; }
    if (e.ctrlKey || e.metaKey || e.altKey || !state.photo.size) return;
    // the photo's keys act where the pointer is over the photo, or when the map has not the focus (Leaflet
    // zooms and pans the map on the same keys)
    const overPhoto = lastPointer !== null, inMap = $("map").contains(document.activeElement);
    if (!overPhoto && inMap) return;
    const step = e.shiftKey ? 1 : 0.1;
    const arrows = {arrowleft: [-step, 0], arrowright: [step, 0], arrowup: [0, -step], arrowdown: [0, step]};
    const photoKey = arrows[key] || ["+", "=", "-", "_", "0"].includes(key);
    if (photoKey) { e.preventDefault(); e.stopPropagation(); }           // not also the map's
    if (arrows[key]) nudge(...arrows[key]);
    else if (key === "+" || key === "=") zoomAt(...zoomCentre(), 2);
    else if (key === "-" || key === "_") zoomAt(...zoomCentre(), 0.5);
    else if (key === "0") { view = {zoom: 1, x: 0, y: 0}; applyView(); }
  }, true);                  // capture: before Leaflet's keyboard handler on the focused map
  window.addEventListener("resize", applyView);
  readControls();
  if (!(await restoreSession())) {
    status("choose or drop a photo; load a layer of candidate landmarks, a scanned map or a problem file");
  }
  document.body.dataset.ready = "yes";
}

start();
