// The renderer of one interactive figure, off the page's main thread (a dedicated worker that
// theme/figures.js starts; a static file of the book, so that it keeps its name and the page can
// find it from path_to_root).
//
// The page sends, in this order:
//   { module, id }                    the compiled WebAssembly module and the figure's id; the
//                                     answer is { figure } (its entry of the module's catalogue)
//                                     or { unknown: true };
//   { generation, level, values }     a render of the figure at a level with its controls'
//                                     values; the answer is { generation, level, width, height,
//                                     pixels } (the RGBA bytes, their buffer transferred) or
//                                     { generation, level, error }.
// One request is rendered at a time, in the order they come: the page asks for a level only
// once the one before is back, and drops what a newer change has made stale.
"use strict";

let ready = null;

self.onmessage = (event) => {
  const message = event.data;
  if (message.module) {
    ready = WebAssembly.instantiate(message.module, {}).then((instance) => {
      const exports = instance.exports;
      const catalogue = JSON.parse(text(exports, exports.drt_catalogue_ptr(), exports.drt_catalogue_len()));
      const index = catalogue.findIndex((figure) => figure.id === message.id);
      self.postMessage(index < 0 ? { unknown: true } : { figure: catalogue[index] });
      return { exports, index };
    });
    ready.catch((error) => self.postMessage({ error: String(error) }));
    return;
  }
  ready.then(({ exports, index }) => render(exports, index, message))
    .catch((error) => self.postMessage({ generation: message.generation, level: message.level, error: String(error) }));
};

function text(exports, ptr, len) {
  return new TextDecoder().decode(new Uint8Array(exports.memory.buffer, ptr, len));
}

function render(exports, index, { generation, level, values }) {
  values.forEach((value, i) => exports.drt_set_value(i, value));
  if (!exports.drt_render(index, level)) {
    const error = text(exports, exports.drt_message_ptr(), exports.drt_message_len());
    self.postMessage({ generation, level, error });
    return;
  }
  const width = exports.drt_picture_width();
  const height = exports.drt_picture_height();
  // A copy out of the module's memory, whose buffer is handed to the page rather than copied.
  const pixels = new Uint8ClampedArray(exports.memory.buffer, exports.drt_picture_ptr(), width * height * 4).slice();
  self.postMessage({ generation, level, width, height, pixels }, [pixels.buffer]);
}
