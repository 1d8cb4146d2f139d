// Runs an exported ONNX model (elman-export --format onnx) in ONNX Runtime
// over a sequence, state carried, and compares each output with elman-test
// --outputs. Usage: node ort_replay.js MODEL INPUTS.tsv EXPECTED.tsv TOLERANCE
// STATE.txt (NODE_PATH must reach onnxruntime-node). STATE.txt holds the first
// step's state_in (the model's metadata entry initial_state). Exit status 0
// when every output is within TOLERANCE, 1 otherwise; prints the largest
// difference.
'use strict';
const fs = require('fs');
const ort = require('onnxruntime-node');

function rows(file) {
  return fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.length > 0)
      .map((l) => l.trim().split(/\s+/).map(Number));
}

async function main() {
  const [model, inputsFile, expectedFile, toleranceText, stateFile] = process.argv.slice(2);
  const tolerance = Number(toleranceText);
  const inputs = rows(inputsFile);
  const expected = rows(expectedFile);
  if (inputs.length !== expected.length || inputs.length === 0) {
    console.log(`ort_replay: ${inputs.length} input rows but ${expected.length} expected rows`);
    process.exit(1);
  }
  const session = await ort.InferenceSession.create(model);
  const initial = rows(stateFile)[0];
  let state = new ort.Tensor('float32', Float32Array.from(initial), [1, initial.length]);
  let worst = 0, where = '';
  for (let p = 0; p < inputs.length; ++p) {
    const feeds = {input: new ort.Tensor('float32', Float32Array.from(inputs[p]), [1, inputs[p].length])};
    feeds.state_in = state;
    const result = await session.run(feeds);
    // A copy: the runtime may reuse an output's memory in the next run.
    state = new ort.Tensor('float32', Float32Array.from(result.state_out.data), result.state_out.dims);
    const out = result.output.data;
    if (out.length !== expected[p].length) {
      console.log(`ort_replay: pattern ${p + 1}: ${out.length} outputs, expected ${expected[p].length}`);
      process.exit(1);
    }
    for (let k = 0; k < out.length; ++k) {
      const d = Math.abs(out[k] - expected[p][k]);
      if (!(d <= worst)) { worst = d; where = `pattern ${p + 1} output ${k + 1}`; }
    }
  }
  console.log(`ort_replay: ${inputs.length} steps, largest difference ${worst} (${where})`);
  process.exit(worst <= tolerance ? 0 : 1);
}

main().catch((e) => { console.log(`ort_replay: ${e.message}`); process.exit(1); });
