// Opens an MCAP file with @mcap/core's indexed reader, zstd and lz4 chunks decoded by the wasm packages
// (shared by the node readers, writer and checks).

import { McapIndexedReader } from "@mcap/core";
import { open } from "node:fs/promises";
import * as zstd from "@foxglove/wasm-zstd";
import lz4 from "@foxglove/wasm-lz4";

export const decompressHandlers = {
  zstd: (buffer, size) => zstd.decompress(buffer, Number(size)),
  lz4: (buffer, size) => lz4(buffer, Number(size)),
};

// Resolves to { reader, close }; call close() when done with the reader. Rejects if the file cannot be
// opened or has no valid summary.
export async function openIndexedMcap(path) {
  // The wasm modules load asynchronously; decompress fails before they have.
  await Promise.all([zstd.isLoaded, lz4.isLoaded]);
  const handle = await open(path, "r");
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      const { bytesRead } = await handle.read(buffer, 0, buffer.length, Number(offset));
      if (bytesRead !== buffer.length) throw new Error(`${path}: short read at ${offset}`);
      return buffer;
    },
  };
  try {
    const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
    return { reader, close: () => handle.close() };
  } catch (error) {
    await handle.close();
    throw error;
  }
}
