// Headless Chromium renders an exported asset with three.js (the asset's own viewer.html: GLTFLoader, the learned
// light as environment) from dataset test cameras and compares it with the tool's renders of the same cameras:
// the unlit base colour against `_base_color.png` (or `_albedo.png`), the lit view against `_rerender.png`. PSNR
// is over the pixels both renders cover fully (the tool's `_opacity` = 1 and the browser's coverage = 1, so
// anti-aliased silhouettes do not count), on the 8-bit sRGB values both write.
//
//     node browser_check.mjs --asset RUN/asset --renders DIR --data DATASET [--views 3] [--shots DIR]
//
// Cameras come from DATASET/transforms_test.json (NeRF layout: camera-to-world in OpenGL axes, cx, cy with pixel
// centres at +1/2) and are moved into the asset frame with asset.json's world_to_asset. Prints one JSON object.

import fs from 'node:fs';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const args = Object.fromEntries(
  process.argv.slice(2).reduce((pairs, a, i, all) => (a.startsWith('--') ? [...pairs, [a.slice(2), all[i + 1]]] : pairs), []),
);
for (const key of ['asset', 'renders', 'data']) {
  if (!args[key]) throw new Error(`--${key} is required`);
}
const views = Number(args.views || 3);
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';

const asset = JSON.parse(fs.readFileSync(path.join(args.asset, 'asset.json'), 'utf8'));
const transforms = JSON.parse(fs.readFileSync(path.join(args.data, 'transforms_test.json'), 'utf8'));
const M = asset.frame.world_to_asset; // row-major 4 × 4, a similarity
const scale = Math.cbrt(
  M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
    M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
    M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]),
);

/** The camera-to-asset matrix (column-major, three.js axes: OpenGL's) of a NeRF frame's camera-to-world. */
function cameraToAsset(c2w) {
  const out = new Array(16).fill(0);
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 4; c++) {
      let v = 0;
      for (let k = 0; k < 4; k++) v += M[r][k] * c2w[k][c];
      // The rotation columns lose the similarity's scale; the position keeps it.
      out[c * 4 + r] = c < 3 ? v / scale : v;
    }
  }
  out[15] = 1;
  return out;
}

/** OpenGL projection (column-major) of pinhole intrinsics with pixel centres at +1/2. */
function projection(fx, fy, cx, cy, w, h, near, far) {
  const p = new Array(16).fill(0);
  p[0] = (2 * fx) / w;
  p[5] = (2 * fy) / h;
  p[8] = 1 - (2 * cx) / w;
  p[9] = (2 * cy) / h - 1;
  p[10] = -(far + near) / (far - near);
  p[11] = -1;
  p[14] = (-2 * far * near) / (far - near);
  return p;
}

const png = (file) => 'data:image/png;base64,' + fs.readFileSync(file).toString('base64');

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--allow-file-access-from-files'],
});
const results = [];
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('file://' + path.resolve(args.asset, 'viewer.html'));
  await page.evaluate(() => window.viewer.ready);
  if (errors.length) throw new Error(errors.join('\n'));
  for (const frame of transforms.frames.slice(0, views)) {
    const name = path.basename(frame.file_path).replace(/\.[a-z]+$/i, '');
    const reference = (suffix) => path.join(args.renders, `${name}${suffix}.png`);
    const unlitReference = fs.existsSync(reference('_base_color')) ? '_base_color' : '_albedo';
    // The renders may be downscaled (`render --downscale k`): the intrinsics scale with the PNG's width.
    const header = fs.readFileSync(reference('_opacity'));
    const [w, h] = [header.readUInt32BE(16), header.readUInt32BE(20)];
    const fullWidth = frame.w || transforms.w || w;
    const k = fullWidth / w;
    const fx = (frame.fl_x || transforms.fl_x || (0.5 * fullWidth) / Math.tan(0.5 * transforms.camera_angle_x)) / k;
    const fy = (frame.fl_y || transforms.fl_y || fx * k) / k;
    const cx = (frame.cx ?? transforms.cx ?? 0.5 * fullWidth) / k;
    const cy = (frame.cy ?? transforms.cy ?? (0.5 * h * k)) / k;
    const view = { cameraToWorld: cameraToAsset(frame.transform_matrix), projection: projection(fx, fy, cx, cy, w, h, 0.01, 100), width: w, height: h };
    const measured = await page.evaluate(
      async ({ view, refs }) => {
        const decode = async (url) => {
          const image = new Image();
          image.src = url;
          await image.decode();
          const canvas = new OffscreenCanvas(image.width, image.height);
          const context = canvas.getContext('2d');
          context.drawImage(image, 0, 0);
          return context.getImageData(0, 0, image.width, image.height).data;
        };
        const grab = (mode) => {
          window.viewer.setMode(mode);
          window.viewer.setView(view);
          const gl = document.querySelector('canvas');
          const canvas = new OffscreenCanvas(view.width, view.height);
          const context = canvas.getContext('2d');
          context.drawImage(gl, 0, 0);
          return { data: context.getImageData(0, 0, view.width, view.height).data, url: gl.toDataURL('image/png') };
        };
        const coverage = grab('coverage').data;
        const opacity = await decode(refs.opacity);
        const psnr = (a, b) => {
          let sum = 0;
          let n = 0;
          for (let i = 0; i < a.length; i += 4) {
            if (coverage[i] < 255 || opacity[i] < 255) continue;
            for (let c = 0; c < 3; c++) sum += ((a[i + c] - b[i + c]) / 255) ** 2;
            n += 3;
          }
          return { psnr: 10 * Math.log10(n / Math.max(sum, 1e-12)), pixels: n / 3 };
        };
        const base = grab('base');
        const lit = grab('lit');
        window.viewer.setMode('lit');
        return {
          base: psnr(base.data, await decode(refs.unlit)),
          lit: psnr(lit.data, await decode(refs.rerender)),
          shots: { base: base.url, lit: lit.url },
        };
      },
      { view, refs: { opacity: png(reference('_opacity')), unlit: png(reference(unlitReference)), rerender: png(reference('_rerender')) } },
    );
    if (args.shots) {
      fs.mkdirSync(args.shots, { recursive: true });
      for (const [kind, url] of Object.entries(measured.shots)) {
        fs.writeFileSync(path.join(args.shots, `${name}_${kind}.png`), Buffer.from(url.split(',')[1], 'base64'));
      }
    }
    results.push({
      view: name,
      size: [w, h],
      pixels: measured.base.pixels,
      base_colour_psnr: Number(measured.base.psnr.toFixed(2)),
      base_colour_reference: `${name}${unlitReference}.png`,
      lit_psnr: Number(measured.lit.psnr.toFixed(2)),
    });
  }
} finally {
  await browser.close();
}
const mean = (key) => Number((results.reduce((s, r) => s + r[key], 0) / results.length).toFixed(2));
console.log(JSON.stringify({ asset: args.asset, views: results, mean_base_colour_psnr: mean('base_colour_psnr'), mean_lit_psnr: mean('lit_psnr') }, null, 2));
