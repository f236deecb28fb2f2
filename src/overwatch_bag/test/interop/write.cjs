// node write.cjs OUT_DIR
// Writes MCAP files with @mcap/core's writer for overwatch_bag to read: unchunked.mcap,
// chunked_none.mcap, chunked_zstd.mcap, chunked_lz4.mcap (same content, small chunks so there
// are many), and expected.json describing that content. Deterministic (no randomness).
"use strict";
const fs = require("fs");
const path = require("path");
const { McapWriter } = require("@mcap/core");
const zstd = require("@foxglove/wasm-zstd");
const lz4 = require("lz4js");

class MemoryWritable {
  constructor() {
    this.chunks = [];
    this.size = 0n;
  }
  position() {
    return this.size;
  }
  async write(buffer) {
    this.chunks.push(Buffer.from(buffer));
    this.size += BigInt(buffer.byteLength);
  }
  bytes() {
    return Buffer.concat(this.chunks);
  }
}

const topics = [
  { topic: "/r4/cmd_vel", type: "geometry_msgs/msg/Twist", text: "Vector3 linear\nVector3 angular\n" },
  { topic: "/r4/sonar", type: "overwatch_msgs/msg/SonarRing", text: "float32[] ranges\n" },
  { topic: "/r5/cmd_vel", type: "geometry_msgs/msg/Twist", text: "Vector3 linear\nVector3 angular\n" },
];

// Message i: on topic i % 3, log time not monotonic (every 7th message is 5 ms older).
function messages() {
  const out = [];
  for (let i = 0; i < 240; ++i) {
    const size = 4 + ((i * 37) % 1500);
    const data = Buffer.alloc(size);
    data.set([0, 1, 0, 0]);  // CDR little-endian encapsulation header
    for (let b = 4; b < size; ++b) data[b] = (i * 31 + b * 7) & 0xff;
    const log = 1_700_000_000_000_000_000n + BigInt(i) * 1_000_000n - (i % 7 === 0 ? 5_000_000n : 0n);
    out.push({ topic: topics[i % 3].topic, log_time: log, publish_time: log - 1000n, sequence: i, data });
  }
  return out;
}

async function write(file, options) {
  const writable = new MemoryWritable();
  const writer = new McapWriter({ writable, ...options });
  await writer.start({ profile: "ros2", library: "@mcap/core interop test" });
  const schemaIds = new Map();
  const channelIds = new Map();
  for (const t of topics) {
    if (!schemaIds.has(t.type)) {
      schemaIds.set(t.type, await writer.registerSchema({ name: t.type, encoding: "ros2msg", data: Buffer.from(t.text) }));
    }
    const metadata = new Map([["offered_qos_profiles", ""]]);
    channelIds.set(t.topic, await writer.registerChannel({ topic: t.topic, schemaId: schemaIds.get(t.type), messageEncoding: "cdr", metadata }));
  }
  for (const m of messages()) {
    await writer.addMessage({ channelId: channelIds.get(m.topic), sequence: m.sequence, logTime: m.log_time, publishTime: m.publish_time, data: m.data });
  }
  await writer.addMetadata({ name: "rosbag2", metadata: new Map([["ROS_DISTRO", "humble"]]) });
  await writer.end();
  fs.writeFileSync(file, writable.bytes());
}

async function main() {
  const out = process.argv[2];
  await zstd.isLoaded;
  const chunkSize = 8 * 1024;
  await write(path.join(out, "unchunked.mcap"), { useChunks: false });
  await write(path.join(out, "chunked_none.mcap"), { useChunks: true, chunkSize });
  await write(path.join(out, "chunked_zstd.mcap"), {
    useChunks: true, chunkSize,
    compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) }),
  });
  await write(path.join(out, "chunked_lz4.mcap"), {
    useChunks: true, chunkSize,
    compressChunk: (data) => ({ compression: "lz4", compressedData: Uint8Array.from(lz4.compress(data)) }),
  });
  const expected = {
    topics: topics.map((t) => ({ topic: t.topic, type: t.type, text: t.text })),
    messages: messages().map((m) => ({ topic: m.topic, log_time: m.log_time.toString(), publish_time: m.publish_time.toString(), sequence: m.sequence, data: m.data.toString("hex") })),
  };
  fs.writeFileSync(path.join(out, "expected.json"), JSON.stringify(expected));
  console.log("OK wrote 4 files");
}

main().catch((e) => {
  console.log(`FAIL ${e.message}`);
  process.exit(1);
});
