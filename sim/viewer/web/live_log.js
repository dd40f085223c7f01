// The live page's log: the columns the session's description names, and the rows of the states received,
// in arrays of a fixed length that the drawing binds to once (as it binds to a replay's log.stlog). When
// they are full the older half is dropped. Text columns keep their latest text.
export const HISTORY_ROWS = 1800;  // 60 s of states at 30 a second

export function createLiveLog(hello) {
  const columns = hello.columns;
  const index = new Map(columns.map((c, i) => [c.name, i]));
  const data = columns.map(() => new Float64Array(HISTORY_ROWS).fill(NaN));
  const textColumns = columns.filter((c) => c.format === 'text').map((c) => c.name);
  const texts = new Map(textColumns.map((name) => [name, '']));
  const log = {
    meta: { scenario: hello.scenario, engine: hello.engine, control_period_s: String(hello.control_period_s) },
    columns,
    rows: 0,
    has: (name) => index.has(name),
    column(name) {
      if (!index.has(name)) throw new Error(`live session: no column '${name}'`);
      return data[index.get(name)];
    },
    text: (name) => texts.get(name) ?? '',
    // Appends a state's row (numbers, null for NaN) and its texts; returns the row's index.
    append(row, rowTexts) {
      if (row.length !== columns.length)
        throw new Error(`live session: a state of ${row.length} values for ${columns.length} columns`);
      if (log.rows === HISTORY_ROWS) {
        const keep = HISTORY_ROWS / 2;
        for (const d of data) d.copyWithin(0, HISTORY_ROWS - keep);
        log.rows = keep;
      }
      const r = log.rows++;
      for (let c = 0; c < row.length; ++c) data[c][r] = row[c] ?? NaN;
      textColumns.forEach((name, i) => texts.set(name, rowTexts[i] ?? ''));
      return r;
    },
    // Every column of row r (text columns as their latest text).
    row: (r) => Object.fromEntries(columns.map((c, i) => [c.name, c.format === 'text' ? texts.get(c.name) : data[i][r]])),
  };
  return log;
}
