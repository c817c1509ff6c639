// Draws the operator's panel (gui_model.js) on a 2-D canvas, laid out as the simulator's GUI
// frame (host_sim/render_gui.cpp): the head camera's picture behind everything, each arm's
// state in the top corners, the countdown at the top centre, the torso gauge on the right,
// the mini-map bottom left, warnings bottom centre; the page adds the link and e-stop lines.
// The desktop shows the canvas itself; in the headset it is the texture of a panel that
// follows the view (xr_view.js).

export const PANEL_WIDTH = 960;
export const PANEL_HEIGHT = 540;

function rounded(ctx, x, y, w, h, r) {
  ctx.beginPath();
  ctx.moveTo(x + r, y);
  ctx.arcTo(x + w, y, x + w, y + h, r);
  ctx.arcTo(x + w, y + h, x, y + h, r);
  ctx.arcTo(x, y + h, x, y, r);
  ctx.arcTo(x, y, x + w, y, r);
  ctx.closePath();
}

function text(ctx, x, y, s, size, bold = false, color = '#fff') {
  ctx.font = `${bold ? 'bold ' : ''}${size}px sans-serif`;
  ctx.fillStyle = color;
  ctx.fillText(s, x, y);
}

function background(ctx, camera, w, h) {
  if (camera) {
    // Cover the panel, keeping the picture's aspect.
    const k = Math.max(w / camera.width, h / camera.height);
    const dw = camera.width * k;
    const dh = camera.height * k;
    ctx.drawImage(camera, (w - dw) / 2, (h - dh) / 2, dw, dh);
    return;
  }
  const g = ctx.createLinearGradient(0, 0, 0, h);
  g.addColorStop(0, 'rgb(82,87,97)');
  g.addColorStop(1, 'rgb(41,38,36)');
  ctx.fillStyle = g;
  ctx.fillRect(0, 0, w, h);
  text(ctx, w / 2 - 95, h / 2, 'head camera view', 20, false, 'rgba(255,255,255,0.25)');
}

function armPanel(ctx, x, y, a) {
  rounded(ctx, x, y, 220, 92, 10);
  ctx.fillStyle = 'rgba(0,0,0,0.55)';
  ctx.fill();
  text(ctx, x + 12, y + 24, a.name, 15, true);
  rounded(ctx, x + 110, y + 8, 98, 24, 6);
  ctx.fillStyle = a.color;
  ctx.fill();
  text(ctx, x + 118, y + 25, a.state, a.state.length > 7 ? 11 : 14, true);
  text(ctx, x + 12, y + 52, a.line, 13, false, '#e6e6e6');
  if (a.warning) {
    text(ctx, x + 12, y + 78, a.warning, 13, true, '#ff9919');
  }
}

function torsoGauge(ctx, x, y, t) {
  const h = 220;
  rounded(ctx, x - 10, y - 30, 80, h + 70, 10);
  ctx.fillStyle = 'rgba(0,0,0,0.55)';
  ctx.fill();
  text(ctx, x, y - 10, 'TORSO', 13, true);
  ctx.fillStyle = '#4d4d4d';
  ctx.fillRect(x + 15, y, 30, h);
  if (t) {
    ctx.fillStyle = '#4099f2';
    ctx.fillRect(x + 15, y + h * (1 - t.fraction), 30, h * t.fraction);
    text(ctx, x + 2, y + h + 25, t.text, 13);
  }
}

function minimap(ctx, cx, cy, radiusPx, m) {
  ctx.beginPath();
  ctx.arc(cx, cy, radiusPx + 8, 0, 2 * Math.PI);
  ctx.fillStyle = 'rgba(0,0,0,0.6)';
  ctx.fill();
  if (!m) {
    text(ctx, cx - 40, cy + radiusPx + 28, 'no status', 13);
    return;
  }
  const k = radiusPx / m.rangeM;
  // The red zone: within the red distance of the footprint, strong while red.
  ctx.beginPath();
  ctx.arc(cx, cy, m.redRadiusM * k, 0, 2 * Math.PI);
  ctx.fillStyle = m.red ? 'rgba(230,26,26,0.55)' : 'rgba(230,26,26,0.18)';
  ctx.fill();
  ctx.beginPath();
  ctx.arc(cx, cy, m.footprintM * k, 0, 2 * Math.PI);
  ctx.fillStyle = '#b3b3bf';
  ctx.fill();
  // Heading: the robot's +x up on the map, +y (its left) to the left.
  ctx.beginPath();
  ctx.moveTo(cx, cy);
  ctx.lineTo(cx, cy - m.footprintM * k);
  ctx.strokeStyle = '#1a1a1a';
  ctx.lineWidth = 2;
  ctx.stroke();
  ctx.fillStyle = m.color;
  for (const [x, y] of m.points) {
    ctx.beginPath();
    ctx.arc(cx - y * k, cy - x * k, 3, 0, 2 * Math.PI);
    ctx.fill();
  }
  text(ctx, cx - 45, cy + radiusPx + 28, m.text, 13);
}

function banner(ctx, w, y, s, fill) {
  ctx.font = 'bold 15px sans-serif';
  const width = Math.max(300, ctx.measureText(s).width + 20);
  rounded(ctx, w / 2 - width / 2, y - 21, width, 28, 6);
  ctx.fillStyle = fill;
  ctx.fill();
  text(ctx, w / 2 - width / 2 + 10, y, s, 15, true);
}

/**
 * Draws `model` (gui_model.js guiModel) on ctx, a PANEL_WIDTH x PANEL_HEIGHT canvas.
 * camera: the last camera frame (an ImageBitmap or image) or null.
 */
export function drawPanel(ctx, model, camera = null) {
  const w = PANEL_WIDTH;
  const h = PANEL_HEIGHT;
  ctx.save();
  background(ctx, camera, w, h);
  armPanel(ctx, 20, 20, model.arms[0]);
  armPanel(ctx, w - 240, 20, model.arms[1]);
  torsoGauge(ctx, w - 90, 170, model.torso);
  minimap(ctx, 130, h - 150, 100, model.minimap);

  if (model.countdown) {
    rounded(ctx, w / 2 - 70, 14, 140, 50, 10);
    ctx.fillStyle = 'rgba(0,0,0,0.6)';
    ctx.fill();
    text(ctx, w / 2 - 48, 52, model.countdown.text, 32, true,
         model.countdown.red ? '#ff4033' : '#fff');
  }

  // The link line and the e-stop sit above the status warnings.
  const lines = [];
  if (model.estop.text) {
    lines.push([model.estop.text, model.estop.color]);
  }
  if (!model.link.ok) {
    lines.push([model.link.text, 'rgba(179,26,26,0.9)']);
  }
  for (const s of model.warnings) {
    lines.push([s, 'rgba(204,89,0,0.85)']);
  }
  let y = h - 40 - 30 * lines.length;
  for (const [s, fill] of lines) {
    banner(ctx, w, y, s, fill);
    y += 30;
  }
  if (model.link.ok) {
    text(ctx, w / 2 - 30, h - 14, model.link.text, 12, true, '#4de666');
  }
  text(ctx, w - 200, h - 14, model.footer, 12, false, 'rgba(255,255,255,0.6)');
  ctx.restore();
}
