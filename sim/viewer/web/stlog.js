// Reader of log.stlog, format version 1 (framework/log/include/stride/log/format.hpp, docs/logs.md):
// records `tag | u32 length | payload`; one SLOG record (version, tab-separated schema), then CHNK records
// (u32 rows, one zstd frame: the chunk's new text values, then rows × columns doubles column by column,
// XORed with the previous row and split into 8 byte planes).
import { decompress } from 'fzstd';

const FORMAT_VERSION = 1;
const RECORD_HEADER = 8;

export class StlogError extends Error {}

function tagAt(bytes, offset) {
  return String.fromCharCode(bytes[offset], bytes[offset + 1], bytes[offset + 2], bytes[offset + 3]);
}

// The complete records of the file; an incomplete last record is the tail of a run still written or killed.
function records(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const found = [];
  let offset = 0;
  while (offset + RECORD_HEADER <= bytes.length) {
    const length = view.getUint32(offset + 4, true);
    const start = offset + RECORD_HEADER;
    if (start + length > bytes.length) break;
    found.push({ tag: tagAt(bytes, offset), offset, payload: bytes.subarray(start, start + length) });
    offset = start + length;
  }
  return found;
}

function parseSchema(name, text) {
  const meta = {};
  const columns = [];
  for (const line of text.split('\n')) {
    if (!line) continue;
    const fields = line.split('\t');
    if (fields[0] === 'meta' && fields.length >= 3) meta[fields[1]] = fields.slice(2).join('\t');
    else if (fields[0] === 'column' && fields.length >= 6)
      columns.push({ name: fields[1], quantity: fields[2], unit: fields[3], format: fields[4], wallClock: fields[5] === '1' });
    else throw new StlogError(`${name}: malformed schema line '${line}' (expected 'meta' or 'column' fields)`);
  }
  return { meta, columns };
}

// Undoes the byte planes (byte b of every word of the block, column by column) and the XOR with the
// previous row: the block's rows × columns doubles, column-major. One pass per plane, in memory order.
function decodeBlock(block, rows, columns) {
  const words = rows * columns;
  const halves = new Uint32Array(2 * words);  // little-endian: low and high half of each word
  for (let b = 0; b < 8; ++b) {
    const plane = block.subarray(b * words, (b + 1) * words);
    const shift = 8 * (b % 4);
    for (let w = 0, h = b >> 2; w < words; ++w, h += 2) halves[h] |= plane[w] << shift;
  }
  for (let c = 0; c < columns; ++c)
    for (let h = 2 * c * rows + 2, end = 2 * (c + 1) * rows; h < end; ++h) halves[h] ^= halves[h - 2];
  return new Float64Array(halves.buffer);
}

/// The whole log: `meta`, `columns` (name, quantity, unit, format, wallClock), `rows`, `column(name)`
/// (a Float64Array, text columns holding codes), `text(name, row)`.
export function readStlog(buffer, name = 'log.stlog') {
  const bytes = new Uint8Array(buffer);
  const all = records(bytes);
  if (all.length === 0 || all[0].tag !== 'SLOG')
    throw new StlogError(`${name}: not a Stride log (expected an SLOG record at byte 0)`);
  const header = all[0].payload;
  const version = new DataView(header.buffer, header.byteOffset, 4).getUint32(0, true);
  if (version !== FORMAT_VERSION)
    throw new StlogError(`${name}: log format version ${version}, this viewer reads version ${FORMAT_VERSION}`);
  const { meta, columns } = parseSchema(name, new TextDecoder().decode(header.subarray(4)));
  const chunks = all.slice(1).filter((r) => r.tag === 'CHNK');
  const rowsOf = (chunk) => new DataView(chunk.payload.buffer, chunk.payload.byteOffset, 4).getUint32(0, true);
  const rows = chunks.reduce((sum, chunk) => sum + rowsOf(chunk), 0);
  const data = columns.map(() => new Float64Array(rows));
  const texts = columns.map(() => []);
  let row = 0;
  for (const chunk of chunks) {
    const n = rowsOf(chunk);
    let frame;
    try {
      frame = decompress(chunk.payload.subarray(4));
    } catch (e) {
      throw new StlogError(`${name}: the chunk at byte ${chunk.offset} does not decompress (${e.message})`);
    }
    const view = new DataView(frame.buffer, frame.byteOffset, frame.byteLength);
    let at = 4;
    for (let a = view.getUint32(0, true); a > 0; --a) {
      const column = view.getUint32(at, true);
      const code = view.getUint32(at + 4, true);
      const length = view.getUint32(at + 8, true);
      texts[column][code] = new TextDecoder().decode(frame.subarray(at + 12, at + 12 + length));
      at += 12 + length;
    }
    if (frame.length - at !== n * columns.length * 8)
      throw new StlogError(`${name}: the chunk at byte ${chunk.offset} holds ${frame.length - at} bytes of values, expected ${n} rows × ${columns.length} columns`);
    const values = decodeBlock(frame.subarray(at), n, columns.length);
    for (let c = 0; c < columns.length; ++c) data[c].set(values.subarray(c * n, (c + 1) * n), row);
    row += n;
  }
  const index = new Map(columns.map((c, i) => [c.name, i]));
  return {
    meta,
    columns,
    rows,
    has: (column) => index.has(column),
    column(column) {
      if (!index.has(column)) throw new StlogError(`${name}: no column '${column}'`);
      return data[index.get(column)];
    },
    text(column, r) {
      return texts[index.get(column)][data[index.get(column)][r]];
    },
  };
}
