// The book's interactive figures: each chapter's renderer, compiled to WebAssembly (book/figures),
// drawing into a canvas under the chapter's static figure.
//
// A page holds `<div class="drt-figure" data-figure="ID"></div>`. The module describes its figures
// (controls, size, levels); this script builds the controls and, whenever one changes, draws
// level 0 at once and each finer level on the next frame, the last at full size. Where the module
// cannot load (a page opened from a file, a browser without WebAssembly, the student's edition),
// the holder says so and the static figure above it stands alone.
(function () {
  "use strict";

  const holders = Array.from(document.querySelectorAll(".drt-figure[data-figure]"));
  if (holders.length === 0) {
    return;
  }
  const root = typeof path_to_root === "string" ? path_to_root : "";
  const moduleUrl = root + "generated/interactive/drt_figures.wasm";

  function unavailable(why) {
    for (const holder of holders) {
      holder.dataset.state = "unavailable";
      holder.textContent = "The interactive figure is not available here (" + why + "); the figure above shows the same scene.";
    }
  }

  if (typeof WebAssembly !== "object" || location.protocol === "file:") {
    unavailable(typeof WebAssembly !== "object" ? "no WebAssembly" : "the page was opened from a file");
    return;
  }

  fetch(moduleUrl)
    .then((response) => {
      if (!response.ok) {
        throw new Error("the module is not part of this edition");
      }
      return response.arrayBuffer();
    })
    .then((bytes) => WebAssembly.instantiate(bytes, {}))
    .then(({ instance }) => start(instance.exports))
    .catch((error) => unavailable(error.message));

  function text(exports, ptr, len) {
    return new TextDecoder().decode(new Uint8Array(exports.memory.buffer, ptr, len));
  }

  function start(exports) {
    const catalogue = JSON.parse(text(exports, exports.drt_catalogue_ptr(), exports.drt_catalogue_len()));
    for (const holder of holders) {
      const index = catalogue.findIndex((figure) => figure.id === holder.dataset.figure);
      if (index < 0) {
        holder.dataset.state = "unknown";
        holder.textContent = "No interactive figure is called " + holder.dataset.figure + ".";
        continue;
      }
      build(exports, holder, index, catalogue[index]);
    }
  }

  function build(exports, holder, index, figure) {
    holder.textContent = "";
    const [width, height] = figure.size;
    const canvas = document.createElement("canvas");
    canvas.width = width;
    canvas.height = height;
    const context = canvas.getContext("2d");
    context.imageSmoothingEnabled = false;
    const controls = document.createElement("div");
    controls.className = "drt-figure-controls";
    const status = document.createElement("p");
    status.className = "drt-figure-status";
    const caption = document.createElement("p");
    caption.className = "drt-figure-caption";
    caption.textContent = figure.caption;

    const inputs = figure.controls.map((control) => {
      const label = document.createElement("label");
      label.textContent = control.label + " ";
      let input;
      if (control.kind === "range") {
        input = document.createElement("input");
        input.type = "range";
        input.min = control.min;
        input.max = control.max;
        input.step = control.step;
        input.value = control.initial;
        const shown = document.createElement("output");
        shown.textContent = input.value;
        input.addEventListener("input", () => { shown.textContent = input.value; });
        label.append(input, " ", shown);
      } else {
        input = document.createElement("select");
        control.options.forEach((name, i) => input.add(new Option(name, String(i), false, i === control.initial)));
        label.append(input);
      }
      input.addEventListener("input", redraw);
      controls.append(label);
      return input;
    });
    holder.append(canvas, controls, status, caption);

    // Each change starts a new generation; a level of an older one is never drawn.
    let generation = 0;
    function redraw() {
      generation += 1;
      const mine = generation;
      const started = performance.now();
      const times = [];
      holder.dataset.state = "drawing";
      const drawLevel = (level) => {
        if (mine !== generation) {
          return;
        }
        inputs.forEach((input, i) => exports.drt_set_value(i, Number(input.value)));
        if (!exports.drt_render(index, level)) {
          holder.dataset.state = "error";
          status.textContent = text(exports, exports.drt_message_ptr(), exports.drt_message_len());
          console.warn("figure " + figure.id + ": " + status.textContent);
          return;
        }
        const w = exports.drt_picture_width();
        const h = exports.drt_picture_height();
        const bytes = new Uint8ClampedArray(exports.memory.buffer, exports.drt_picture_ptr(), w * h * 4);
        const picture = new ImageData(new Uint8ClampedArray(bytes), w, h);
        if (w === width && h === height) {
          context.putImageData(picture, 0, 0);
        } else {
          createImageBitmap(picture).then((bitmap) => {
            if (mine === generation) {
              context.drawImage(bitmap, 0, 0, width, height);
            }
          });
        }
        times.push(Math.round(performance.now() - started));
        if (level + 1 < figure.levels) {
          status.textContent = "refining… first image in " + times[0] + " ms";
          requestAnimationFrame(() => drawLevel(level + 1));
        } else {
          holder.dataset.firstMs = times[0];
          holder.dataset.refinedMs = times[times.length - 1];
          holder.dataset.state = "refined";
          status.textContent = figure.levels > 1
            ? "first image in " + times[0] + " ms, full size in " + times[times.length - 1] + " ms"
            : "drawn in " + times[0] + " ms";
        }
      };
      requestAnimationFrame(() => drawLevel(0));
    }
    redraw();
  }
})();
