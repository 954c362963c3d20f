// Plays a recorded walk with three.js's AnimationMixer in plain Node and
// checks the pose at one time against the posture file.
//
//   node tools/viewer-checks/three_animation.mjs WALK.(glb|gltf) POSE.json [TOLERANCE_DEG TOLERANCE_CM]
//
// POSE.json is what tools/viewer-checks/expected_pose.py printed. Loads the
// file with GLTFLoader (fetch of file: URLs and createImageBitmap stood in
// for, as three_load.mjs explains; here images are only sized from their
// header, three_load.mjs checks them), plays the first animation from 0 with
// an AnimationMixer, sets the mixer to POSE.time and compares the joint's
// local quaternion and the body's local position (glTF axes: three keeps
// them). Also: the clip's duration must be the walk's and every channel must
// have bound to a node. Prints a final line "RESULT {json}"; exits 1 on a
// mismatch, 2 if loading failed.
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';
import { resolveObjectURL } from 'node:buffer';

globalThis.self ??= globalThis;
globalThis.ProgressEvent ??= class ProgressEvent {
  constructor(type, init = {}) {
    Object.assign(this, { type, lengthComputable: !!init.lengthComputable, loaded: init.loaded || 0, total: init.total || 0 });
  }
};
const realFetch = globalThis.fetch;
globalThis.fetch = async (input, init) => {
  const url = typeof input === 'string' ? input : input.url;
  if (url.startsWith('file:')) return new Response(readFileSync(fileURLToPath(url)), { status: 200 });
  if (url.startsWith('blob:')) return new Response(resolveObjectURL(url), { status: 200 });
  return realFetch(input, init);
};
globalThis.createImageBitmap = async (blob) => {
  const b = Buffer.from(await blob.arrayBuffer());
  const png = b.length >= 24 && b.readUInt32BE(0) === 0x89504e47;
  return { width: png ? b.readUInt32BE(16) : 1, height: png ? b.readUInt32BE(20) : 1, close() {} };
};

const THREE = await import('three');
const { GLTFLoader } = await import('three/addons/loaders/GLTFLoader.js');

const [file, posePath, tolDegArg, tolCmArg] = process.argv.slice(2);
if (!file || !posePath) {
  console.error('usage: node three_animation.mjs WALK.(glb|gltf) POSE.json [TOLERANCE_DEG TOLERANCE_CM]');
  process.exit(2);
}
const pose = JSON.parse(readFileSync(posePath, 'utf8'));
const tolDeg = Number(tolDegArg ?? 0.2), tolCm = Number(tolCmArg ?? 0.1);
const warnings = [];
const origWarn = console.warn;
console.warn = (...a) => { warnings.push(a.join(' ')); origWarn(...a); };

const abs = resolve(file);
const bytes = readFileSync(abs);
let gltf;
try {
  gltf = await new Promise((ok, fail) =>
    new GLTFLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength),
      pathToFileURL(dirname(abs)).href + '/', ok, fail));
} catch (e) {
  console.log(`three: loading ${file} failed: ${e && e.stack ? e.stack : e}`);
  process.exit(2);
}

const errors = [];
const byNode = (name) => {
  const i = (gltf.parser.json.nodes || []).findIndex((n) => n.name === name);
  let found = null;
  gltf.scene.traverse((o) => {
    const a = gltf.parser.associations.get(o);
    if (a && a.nodes === i) found = o;
  });
  return found;
};
const clip = gltf.animations[0];
if (!clip) {
  console.log(`three: ${file} has no animation`);
  process.exit(1);
}
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.play();
mixer.setTime(pose.time);
gltf.scene.updateMatrixWorld(true);

const joint = byNode(pose.joint), body = byNode('body');
if (!joint || !body) {
  console.log(`three: no Object3D for '${pose.joint}' or 'body'`);
  process.exit(1);
}
const [x, y, z, w] = pose.joint_rotation;
const want = new THREE.Quaternion(x, y, z, w);
const angleDeg = THREE.MathUtils.radToDeg(joint.quaternion.angleTo(want));
const bodyCm = body.position.distanceTo(new THREE.Vector3(...pose.body_translation));
// Bindings that found no node would leave part of the robot still.
const unbound = action._propertyBindings.filter((b) => !b.binding.node).length;
const got = {
  clip: clip.name,
  duration: clip.duration,
  tracks: clip.tracks.length,
  unbound_tracks: unbound,
  time: pose.time,
  joint: pose.joint,
  joint_quaternion: joint.quaternion.toArray(),
  joint_error_deg: angleDeg,
  body_position: body.position.toArray(),
  body_error_cm: bodyCm,
};
console.log(`three: clip '${clip.name}' ${clip.duration} s, ${clip.tracks.length} tracks, ${unbound} unbound`);
console.log(`three: at ${pose.time} s '${pose.joint}' quaternion ${got.joint_quaternion.map((v) => v.toFixed(6)).join(' ')} (off by ${angleDeg.toFixed(4)} deg), body at ${got.body_position.map((v) => v.toFixed(3)).join(' ')} (off by ${bodyCm.toFixed(4)} cm)`);
if (Math.abs(clip.duration - pose.duration) > 1e-4) errors.push(`clip lasts ${clip.duration} s, the walk ${pose.duration} s`);
if (unbound) errors.push(`${unbound} tracks bound to no node`);
if (!(angleDeg <= tolDeg)) errors.push(`joint ${pose.joint} off by ${angleDeg} deg (tolerance ${tolDeg})`);
if (!(bodyCm <= tolCm)) errors.push(`body off by ${bodyCm} cm (tolerance ${tolCm})`);
if (warnings.length) errors.push(`loader warnings: ${warnings.join(' | ')}`);
for (const e of errors) console.log(`three: MISMATCH ${file}: ${e}`);
console.log('RESULT ' + JSON.stringify(got));
process.exit(errors.length ? 1 : 0);
