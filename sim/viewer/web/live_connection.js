// The live page's WebSocket to stride-sim: the session's description first, then states, replies and
// events. send(message) gives the command an id and resolves with its reply (ack or error).
export function connect(token) {
  const query = token ? `?token=${encodeURIComponent(token)}` : '';
  const socket = new WebSocket(`ws://${window.location.host}/live${query}`);
  const waiting = new Map();
  const listeners = { hello: [], state: [], event: [], reply: [], closed: [] };
  let nextId = 1;
  const connection = {
    on: (type, listener) => listeners[type].push(listener),
    send(message) {
      const id = nextId++;
      socket.send(JSON.stringify({ ...message, id }));
      return new Promise((resolve) => waiting.set(id, resolve));
    },
    // A message as it is given (no id, no waiting): what the tests send to see the server refuse it.
    sendRaw: (text) => socket.send(text),
  };
  socket.onmessage = (e) => {
    const message = JSON.parse(e.data);
    if (message.type === 'hello' || message.type === 'state' || message.type === 'event') {
      for (const listener of listeners[message.type]) listener(message);
      return;
    }
    for (const listener of listeners.reply) listener(message);
    const resolve = waiting.get(message.id);
    if (resolve) {
      waiting.delete(message.id);
      resolve(message);
    }
  };
  socket.onclose = (e) => {
    for (const listener of listeners.closed) listener(e);
  };
  return connection;
}
