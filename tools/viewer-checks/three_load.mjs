// Loads gdl2gltf output with three.js's GLTFLoader in plain Node and checks it.
//
//   node tools/viewer-checks/three_load.mjs FILE.(glb|gltf) EXPECTED.json
//
// EXPECTED.json is what tools/viewer-checks/expected_counts.py printed for FILE.
// Prints what three built (node objects, meshes, line objects, triangles, line
// segments, materials, textures) and a final line "RESULT {json}"; exits 1 if a
// count or the node tree disagrees with EXPECTED.json, 2 if the loader reported
// an error (or warned: a warning from three is taken as a failure too).
//
// Node has what GLTFLoader needs except two browser pieces, stood in for here:
// - fetch() of file: and blob: URLs (a .gltf's .bin and images, a .glb's
//   embedded images): the file or the Blob is answered as a 200 Response.
// - createImageBitmap(): there is no image decoder. The stand-in reads the PNG
//   (or JPEG) header for width and height and, for PNG, checks every chunk's
//   CRC and inflates the image data to the size the header implies, so a
//   corrupt or truncated texture still fails; it returns {width, height,
//   close()} without pixels. Nothing is rendered, so three never asks for them.
// - ProgressEvent, which FileLoader builds for its progress callbacks: a
//   plain class with type, lengthComputable, loaded and total.
// GLTFLoader then picks its ImageBitmapLoader path, as in Chrome.
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';
import { resolveObjectURL } from 'node:buffer';
import zlib from 'node:zlib';

globalThis.self ??= globalThis;
globalThis.ProgressEvent ??= class ProgressEvent {
  constructor(type, init = {}) {
    this.type = type;
    this.lengthComputable = !!init.lengthComputable;
    this.loaded = init.loaded || 0;
    this.total = init.total || 0;
  }
};

const realFetch = globalThis.fetch;
globalThis.fetch = async (input, init) => {
  const url = typeof input === 'string' ? input : input.url;
  if (url.startsWith('file:')) {
    const data = readFileSync(fileURLToPath(url)); // throws ENOENT for a missing file
    return new Response(data, { status: 200 });
  }
  if (url.startsWith('blob:')) {
    const blob = resolveObjectURL(url);
    if (!blob) throw new Error(`no Blob for ${url}`);
    return new Response(blob, { status: 200 });
  }
  return realFetch(input, init);
};

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();
function crc32(buf) {
  let c = 0xffffffff;
  for (const b of buf) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

const decodedImages = [];
function checkPng(b) {
  let pos = 8, width = 0, height = 0, bitDepth = 0, colorType = 0, interlace = 0;
  const idat = [];
  let sawEnd = false;
  while (pos + 12 <= b.length) {
    const len = b.readUInt32BE(pos);
    const type = b.toString('latin1', pos + 4, pos + 8);
    if (pos + 12 + len > b.length) throw new Error(`PNG chunk ${type} runs past the end`);
    const body = b.subarray(pos + 8, pos + 8 + len);
    if (crc32(b.subarray(pos + 4, pos + 8 + len)) !== b.readUInt32BE(pos + 8 + len)) {
      throw new Error(`PNG chunk ${type}: bad CRC`);
    }
    if (type === 'IHDR') {
      width = body.readUInt32BE(0); height = body.readUInt32BE(4);
      bitDepth = body[8]; colorType = body[9]; interlace = body[12];
    } else if (type === 'IDAT') idat.push(body);
    else if (type === 'IEND') { sawEnd = true; break; }
    pos += 12 + len;
  }
  if (!sawEnd) throw new Error('PNG has no IEND');
  if (!width || !height) throw new Error('PNG has no IHDR or a zero size');
  const channels = { 0: 1, 2: 3, 3: 1, 4: 2, 6: 4 }[colorType];
  if (!channels) throw new Error(`PNG colour type ${colorType}`);
  const raw = zlib.inflateSync(Buffer.concat(idat));
  if (!interlace) {
    const want = height * (1 + Math.ceil((width * channels * bitDepth) / 8));
    if (raw.length !== want) throw new Error(`PNG data inflates to ${raw.length} bytes, ${want} expected`);
  }
  return { width, height };
}
function checkJpeg(b) {
  let pos = 2;
  while (pos + 4 <= b.length) {
    if (b[pos] !== 0xff) throw new Error('JPEG: bad marker');
    const m = b[pos + 1], len = b.readUInt16BE(pos + 2);
    if (m >= 0xc0 && m <= 0xcf && m !== 0xc4 && m !== 0xc8 && m !== 0xcc) {
      return { height: b.readUInt16BE(pos + 5), width: b.readUInt16BE(pos + 7) };
    }
    pos += 2 + len;
  }
  throw new Error('JPEG: no frame header');
}
const imageErrors = [];
globalThis.createImageBitmap = async (blob) => {
  const b = Buffer.from(await blob.arrayBuffer());
  let size;
  try {
    if (b.length >= 8 && b.readUInt32BE(0) === 0x89504e47) size = checkPng(b);
    else if (b.length >= 3 && b[0] === 0xff && b[1] === 0xd8) size = checkJpeg(b);
    else throw new Error('image is neither PNG nor JPEG');
  } catch (e) {
    imageErrors.push(e.message);
    throw e;
  }
  decodedImages.push(size);
  return { ...size, close() {} };
};

const THREE = await import('three');
const { GLTFLoader } = await import('three/addons/loaders/GLTFLoader.js');

const [file, expectedPath] = process.argv.slice(2);
if (!file || !expectedPath) {
  console.error('usage: node three_load.mjs FILE.(glb|gltf) EXPECTED.json');
  process.exit(2);
}
const expected = JSON.parse(readFileSync(expectedPath, 'utf8'));

const warnings = [];
const origWarn = console.warn, origError = console.error;
console.warn = (...a) => { warnings.push(a.join(' ')); origWarn(...a); };
console.error = (...a) => { warnings.push(a.join(' ')); origError(...a); };

const abs = resolve(file);
const bytes = readFileSync(abs);
const arrayBuffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const resourcePath = pathToFileURL(dirname(abs)).href + '/';
const manager = new THREE.LoadingManager();
const managerErrors = [];
manager.onError = (url) => managerErrors.push(url);
const loader = new GLTFLoader(manager);

let gltf;
try {
  gltf = await new Promise((ok, fail) => loader.parse(arrayBuffer, resourcePath, ok, fail));
} catch (e) {
  console.log(`three: loading ${file} failed: ${e && e.stack ? e.stack : e}`);
  process.exit(2);
}
console.warn = origWarn; console.error = origError;

const parser = gltf.parser;
let meshes = 0, lineObjects = 0, points = 0, triangles = 0, lines = 0, objects = 0;
const usedMaterials = new Set();
const nodeObject = new Map(); // glTF node index -> Object3D
gltf.scene.traverse((o) => {
  if (o !== gltf.scene) objects++;
  const assoc = parser.associations.get(o);
  if (assoc && assoc.nodes !== undefined) nodeObject.set(assoc.nodes, o);
  const g = o.geometry;
  if (o.isMesh) {
    meshes++;
    triangles += (g.index ? g.index.count : g.attributes.position.count) / 3;
  } else if (o.isLineSegments) {
    lineObjects++;
    lines += (g.index ? g.index.count : g.attributes.position.count) / 2;
  } else if (o.isLine) {
    lineObjects++;
    lines += (g.index ? g.index.count : g.attributes.position.count) - (o.isLineLoop ? 0 : 1);
  } else if (o.isPoints) {
    points++;
  }
  if (o.material) [].concat(o.material).forEach((m) => usedMaterials.add(m));
});
const materials = await parser.getDependencies('material');
const textures = await parser.getDependencies('texture');
const badTextures = textures.filter((t) => !t || !t.image || !(t.image.width > 0));

const got = {
  nodes: nodeObject.size,
  objects,
  meshes,
  line_objects: lineObjects,
  triangles,
  lines,
  materials: materials.length,
  materials_in_scene: usedMaterials.size,
  textures: textures.length,
  images_decoded: decodedImages.length,
};
console.log('three: ' + Object.entries(got).map(([k, v]) => `${k}=${v}`).join(' '));

const errors = [];
const want = {
  nodes: expected.nodes,
  meshes: expected.triangle_primitives,
  line_objects: expected.line_primitives,
  triangles: expected.triangles,
  lines: expected.lines,
  materials: expected.materials,
  textures: expected.textures,
  images_decoded: expected.images,
};
if (meshes + lineObjects + points !== expected.primitives) {
  errors.push(`draw objects: three made ${meshes + lineObjects + points}, the file has ${expected.primitives} primitives`);
}
for (const [k, v] of Object.entries(want)) {
  if (got[k] !== v) errors.push(`${k}: three has ${got[k]}, the file has ${v}`);
}
if (imageErrors.length) errors.push(`image decoding: ${imageErrors.join(' | ')}`);
if (badTextures.length) errors.push(`${badTextures.length} textures without an image`);
if (warnings.length) errors.push(`loader warnings: ${warnings.join(' | ')}`);
if (managerErrors.length) errors.push(`resources that failed: ${managerErrors.join(', ')}`);

// Node tree: node i's object must be a child of its parent node's object.
// (three renames nodes: PropertyBinding.sanitizeNodeName drops '.', ':', '/',
// '[' and ']', so 'leg1.knee' is the Object3D named 'leg1knee'; the
// association map is used rather than names.)
const parentOf = new Map();
(parser.json.nodes || []).forEach((n, i) => (n.children || []).forEach((c) => parentOf.set(c, i)));
let treeChecked = 0;
for (const [i, o] of nodeObject) {
  const p = parentOf.get(i);
  const wantParent = p === undefined ? null : nodeObject.get(p);
  const gotParent = o.parent === gltf.scene ? null : o.parent;
  if (wantParent !== gotParent) {
    errors.push(`node ${i} (${parser.json.nodes[i].name}): parent is ${gotParent && gotParent.name}, should be ${wantParent && wantParent.name}`);
  }
  treeChecked++;
}
got.tree_checked = treeChecked;
const knee = (parser.json.nodes || []).findIndex((n) => n.name === 'leg1.knee');
if (knee >= 0 && nodeObject.get(knee)) {
  const o = nodeObject.get(knee);
  console.log(`three: node 'leg1.knee' is Object3D '${o.name}', parent '${o.parent && o.parent.name}'`);
}
console.log(`three: node tree: parents checked for ${treeChecked} nodes`);

for (const e of errors) console.log(`three: MISMATCH ${file}: ${e}`);
console.log('RESULT ' + JSON.stringify(got));
process.exit(errors.length ? 1 : 0);
