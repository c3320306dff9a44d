// DIR/frames/index.html: a page that flips through the frames of a run, with nothing to fetch
// from the internet (script, style and icons are inline, the images are the files next to it).
//
// The icons are drawn (inline SVG), not characters: the fonts a machine has need not hold
// U+23EE and its kin, and a missing glyph shows as an empty box. The playhead over the timeline
// and seeking by clicking it need the picture's minute -> pixel mapping; it is written into the
// page from the layout render/ drew the picture with, not measured or guessed here.
#include <cstdio>
#include <string>

#include "app/frames.h"
#include "render/frame_layout.h"  // clock_text()

namespace cohabit::app {

namespace {

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

/// A 16 x 16 icon drawn in the button's text colour.
std::string icon(const std::string& cls, const std::string& shapes) {
  return "<svg class=\"icon " + cls + "\" viewBox=\"0 0 16 16\" width=\"16\" height=\"16\" aria-hidden=\"true\">" +
         shapes + "</svg>";
}

const std::string kFirst = icon("first", "<rect x=\"2\" y=\"3\" width=\"2\" height=\"10\"/><path d=\"M14 3v10L5 8z\"/>");
const std::string kPrev = icon("prev", "<path d=\"M12 3v10L4 8z\"/>");
const std::string kPlay = icon("play-icon", "<path d=\"M4 2.5v11L13.5 8z\"/>");
const std::string kPause = icon("pause-icon", "<rect x=\"3.5\" y=\"3\" width=\"3\" height=\"10\"/><rect x=\"9.5\" y=\"3\" width=\"3\" height=\"10\"/>");
const std::string kNext = icon("next", "<path d=\"M4 3v10l8-5z\"/>");
const std::string kLast = icon("last", "<path d=\"M2 3v10l9-5z\"/><rect x=\"12\" y=\"3\" width=\"2\" height=\"10\"/>");

// The frame names are ours (six digits and .png) and the times are numbers, so the list needs
// no escaping; the title goes through html_escape() and never into the script.
constexpr const char* kScript = R"JS(
const img = document.getElementById('frame');
const slider = document.getElementById('slider');
const label = document.getElementById('label');
const play = document.getElementById('play');
const fps = document.getElementById('fps');
const strip = document.getElementById('strip');
const picture = document.getElementById('timeline');
const playhead = document.getElementById('playhead');
let at = 0, timer = null;
const cache = [];
function load(i) { if (i < frames.length && !cache[i]) { cache[i] = new Image(); cache[i].src = frames[i][0]; } }
// Image pixels of the timeline picture -> pixels on the page (the picture may be shown scaled).
function scale() { return picture.clientWidth / timeline.width; }
function x_of(ms) { return timeline.x0 + Math.min(1, Math.max(0, ms / timeline.span)) * (timeline.x1 - timeline.x0); }
function place_playhead() {
  const s = scale();
  playhead.style.left = (x_of(frames[at][2]) * s - 1) + 'px';
  playhead.style.top = (timeline.top * s) + 'px';
  playhead.style.height = ((timeline.bottom - timeline.top) * s) + 'px';
  playhead.dataset.ms = frames[at][2];
}
function show(i) {
  at = Math.max(0, Math.min(frames.length - 1, i));
  img.src = frames[at][0];
  slider.value = at;
  label.textContent = 'frame ' + (at + 1) + ' / ' + frames.length + ' \u2014 ' + frames[at][1] + ' (' + frames[at][0] + ')';
  place_playhead();
  load(at + 1);
}
// The frame nearest to simulated time `ms`.
function frame_at(ms) {
  let best = 0;
  for (let i = 1; i < frames.length; ++i)
    if (Math.abs(frames[i][2] - ms) < Math.abs(frames[best][2] - ms)) best = i;
  return best;
}
function stop() { if (timer) { clearInterval(timer); timer = null; } play.classList.remove('playing'); play.lastChild.textContent = 'play'; }
function start() {
  if (at >= frames.length - 1) show(0);
  stop();
  timer = setInterval(() => { if (at >= frames.length - 1) stop(); else show(at + 1); }, 1000 / Number(fps.value));
  play.classList.add('playing');
  play.lastChild.textContent = 'pause';
}
play.onclick = () => (timer ? stop() : start());
document.getElementById('prev').onclick = () => { stop(); show(at - 1); };
document.getElementById('next').onclick = () => { stop(); show(at + 1); };
document.getElementById('first').onclick = () => { stop(); show(0); };
document.getElementById('last').onclick = () => { stop(); show(frames.length - 1); };
slider.oninput = () => { stop(); show(Number(slider.value)); };
fps.onchange = () => { if (timer) start(); };
strip.onclick = (e) => {
  const px = (e.clientX - picture.getBoundingClientRect().left) / scale();
  if (px < timeline.x0 - 4 || px > timeline.x1 + 4) return;  // the lane names, the margin
  stop();
  show(frame_at((px - timeline.x0) / (timeline.x1 - timeline.x0) * timeline.span));
};
picture.onload = place_playhead;
window.addEventListener('resize', place_playhead);
document.addEventListener('keydown', (e) => {
  if (e.target === fps) return;
  if (e.key === 'ArrowLeft') { stop(); show(at - 1); e.preventDefault(); }
  else if (e.key === 'ArrowRight') { stop(); show(at + 1); e.preventDefault(); }
  else if (e.key === 'Home') { stop(); show(0); e.preventDefault(); }
  else if (e.key === 'End') { stop(); show(frames.length - 1); e.preventDefault(); }
  else if (e.key === ' ') { timer ? stop() : start(); e.preventDefault(); }
});
slider.max = frames.length - 1;
show(0);
)JS";

}  // namespace

std::string frames_index_html(const std::string& title, const std::vector<FrameFile>& frames,
                              const FrameOptions& options, const render::TimelineLayout& timeline) {
  const std::string t = html_escape(title);
  std::string list = "const frames = [\n";
  for (const FrameFile& f : frames)
    list += "  ['" + f.name + "', '" + render::clock_text(f.time_ms) + "', " + std::to_string(f.time_ms) + "],\n";
  list += "];\n";
  // The playhead runs from the top of the lanes (where the markers' diamonds sit) to the axis.
  list += "const timeline = {width: " + std::to_string(timeline.width) + ", height: " + std::to_string(timeline.height) +
          ", x0: " + number(timeline.axis_x0) + ", x1: " + number(timeline.axis_x1) + ", span: " +
          number(timeline.span_ms) + ", top: " + number(timeline.lanes_top - 12.0F) + ", bottom: " +
          number(timeline.axis_y) + "};\n";
  const std::string w = std::to_string(options.width), h = std::to_string(options.height);
  // No heading: the frame's own header strip names the scenario, right above where one would be.
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + t +
         " \u2014 frames</title>\n<link rel=\"icon\" href=\"data:,\">\n<style>\n"
         "body { font-family: 'DejaVu Sans', sans-serif; background: #2b3440; color: #f4f1ea; margin: 16px; }\n"
         "#frame { display: block; width: " + w + "px; max-width: 100%; height: auto; background: #f4f1ea; }\n"
         ".bar { display: flex; align-items: center; gap: 8px; margin: 8px 0; max-width: " + w + "px; }\n"
         "#slider { flex: 1; }\n"
         "button { font: inherit; padding: 3px 10px; display: inline-flex; align-items: center; gap: 4px; }\n"
         ".icon { fill: currentColor; flex: none; }\n"
         "#play .pause-icon, #play.playing .play-icon { display: none; }\n"
         "#play.playing .pause-icon { display: inline; }\n"
         "#strip { position: relative; display: inline-block; max-width: 100%; margin-top: 16px; cursor: pointer; }\n"
         "#timeline { display: block; max-width: 100%; height: auto; background: #fff; }\n"
         "#playhead { position: absolute; width: 2px; background: #1e6fd9; pointer-events: none; }\n"
         ".hint { color: #aab; font-size: 12px; }\n"
         "</style>\n</head>\n<body>\n"
         "<img id=\"frame\" width=\"" + w + "\" height=\"" + h + "\" alt=\"frame of the simulated home\">\n"
         "<div class=\"bar\">\n"
         "<button id=\"first\" title=\"first frame (Home)\" aria-label=\"first frame\">" + kFirst + "</button>\n"
         "<button id=\"prev\" title=\"previous frame (\u2190)\" aria-label=\"previous frame\">" + kPrev + "</button>\n"
         "<button id=\"play\" title=\"play or pause (space)\">" + kPlay + kPause + "<span>play</span></button>\n"
         "<button id=\"next\" title=\"next frame (\u2192)\" aria-label=\"next frame\">" + kNext + "</button>\n"
         "<button id=\"last\" title=\"last frame (End)\" aria-label=\"last frame\">" + kLast + "</button>\n"
         "<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"frame\">\n"
         "<select id=\"fps\" aria-label=\"frames per second\">"
         "<option>2</option><option>5</option><option selected>10</option><option>20</option><option>30</option>"
         "</select> fps\n</div>\n"
         "<div id=\"label\" class=\"hint\"></div>\n"
         "<div class=\"hint\">keys: \u2190 \u2192 previous / next, space play / pause, Home / End; "
         "click the timeline to go to that minute</div>\n"
         "<div id=\"strip\"><img id=\"timeline\" src=\"../timeline.png\" width=\"" + std::to_string(timeline.width) +
         "\" alt=\"timeline of the run\"><div id=\"playhead\"></div></div>\n"
         "<script>\n" + list + kScript + "</script>\n</body>\n</html>\n";
}

}  // namespace cohabit::app
