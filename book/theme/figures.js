// The book's interactive figures: each chapter's renderer, compiled to WebAssembly (book/figures),
// drawing into a canvas under the chapter's static figure.
//
// A page holds `<div class="drt-figure" data-figure="ID"></div>`. The module describes its figures
// (controls, size, levels); this script builds the controls and, whenever one changes, has the
// figure's worker render level 0 at once and each finer level as soon as the one before is
// drawn, the last at full size. The module runs in the worker alone, so the page stays
// responsive however long a render takes. Where the module cannot load (a page opened from a
// file, a browser without WebAssembly or workers, the student's edition), the holder says so
// and the static figure above it stands alone.
(function () {
  "use strict";

  const holders = Array.from(document.querySelectorAll(".drt-figure[data-figure]"));
  if (holders.length === 0) {
    return;
  }
  const root = typeof path_to_root === "string" ? path_to_root : "";
  const moduleUrl = root + "generated/interactive/drt_figures.wasm";
  const workerUrl = root + "interactive/figures-worker.js";

  function unavailable(why) {
    for (const holder of holders) {
      holder.dataset.state = "unavailable";
      holder.textContent = "The interactive figure is not available here (" + why + "); the figure above shows the same scene.";
    }
  }

  if (typeof WebAssembly !== "object" || typeof Worker !== "function" || location.protocol === "file:") {
    unavailable(typeof WebAssembly !== "object" ? "no WebAssembly"
      : typeof Worker !== "function" ? "no Web Workers" : "the page was opened from a file");
    return;
  }

  // The module is compiled once, asynchronously (off the main thread), and handed to each
  // figure's worker (book/src/interactive/figures-worker.js), which instantiates and runs it.
  fetch(moduleUrl)
    .then((response) => {
      if (!response.ok) {
        throw new Error("the module is not part of this edition");
      }
      return response.arrayBuffer();
    })
    .then((bytes) => WebAssembly.compile(bytes))
    .then((module) => holders.forEach((holder) => start(module, holder)))
    .catch((error) => unavailable(error.message));

  // One worker per figure, so that a figure's render never waits for another's, and a render
  // made stale by a newer change can be stopped by ending its worker alone.
  function start(module, holder) {
    let worker = null;
    let onResult = null;
    const spawn = () => {
      const mine = new Worker(workerUrl);
      mine.onmessage = (event) => {
        if (mine !== worker) {
          return;
        }
        const message = event.data;
        if (message.generation !== undefined) {
          onResult(message);
        } else if (message.figure) {
          if (!onResult) {
            onResult = build(holder, message.figure, {
              post: (request) => worker.postMessage(request),
              restart: () => {
                worker.terminate();
                worker = spawn();
              },
            });
          }
        } else if (message.unknown) {
          holder.dataset.state = "unknown";
          holder.textContent = "No interactive figure is called " + holder.dataset.figure + ".";
        } else {
          holder.dataset.state = "unavailable";
          holder.textContent = "The interactive figure is not available here (" + message.error + "); the figure above shows the same scene.";
        }
      };
      mine.onerror = () => {
        holder.dataset.state = "unavailable";
        holder.textContent = "The interactive figure is not available here (its worker did not start); the figure above shows the same scene.";
      };
      mine.postMessage({ module, id: holder.dataset.figure });
      return mine;
    };
    worker = spawn();
  }

  // Builds the figure's canvas and controls, draws its opening values, and returns what handles
  // the worker's answers. `renderer.post` sends the worker a request; `renderer.restart` ends
  // it and starts a fresh one.
  function build(holder, figure, renderer) {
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

    // Each change starts a new generation; the worker is asked for its levels one at a time,
    // the next once the last is back, and an answer of an older generation is never drawn.
    // A change while the worker renders a quick level 0 waits for it to end; a change during a
    // finer level, which takes up to seconds, ends that render at once in a new worker.
    let generation = 0;
    let busy = null; // the request the worker is rendering: { generation, level }
    let waiting = false; // a newer generation waits for the worker to be free
    let shown = { generation: 0, level: -1 }; // the last picture drawn
    let started = 0;
    let times = [];

    function ask(level) {
      busy = { generation, level };
      renderer.post({ generation, level, values: inputs.map((input) => Number(input.value)) });
    }

    function redraw() {
      generation += 1;
      started = performance.now();
      times = [];
      holder.dataset.state = "drawing";
      if (busy && busy.level > 0) {
        renderer.restart();
        busy = null;
      }
      if (busy) {
        waiting = true;
      } else {
        ask(0);
      }
    }

    // Draws a picture of the current generation over any coarser one, scaled to the canvas.
    function paint(mine, level, picture, then) {
      const newer = () => mine === generation && level > (shown.generation === mine ? shown.level : -1);
      const draw = (image, scaled) => {
        if (newer()) {
          if (scaled) {
            context.drawImage(image, 0, 0, width, height);
          } else {
            context.putImageData(image, 0, 0);
          }
          shown = { generation: mine, level };
          then();
        }
      };
      if (picture.width === width && picture.height === height) {
        draw(picture, false);
      } else {
        createImageBitmap(picture).then((bitmap) => draw(bitmap, true));
      }
    }

    function onResult(message) {
      busy = null;
      if (message.generation !== generation) {
        if (waiting) {
          waiting = false;
          ask(0);
        }
        return;
      }
      if (message.error !== undefined) {
        holder.dataset.state = "error";
        status.textContent = message.error;
        console.warn("figure " + figure.id + ": " + message.error);
        // A module that trapped is left in no state to render again: the next change gets a
        // fresh one.
        renderer.restart();
        return;
      }
      times.push(Math.round(performance.now() - started));
      const level = message.level;
      const last = level + 1 === figure.levels;
      if (!last) {
        ask(level + 1);
      }
      const picture = new ImageData(message.pixels, message.width, message.height);
      paint(generation, level, picture, () => {
        if (!last) {
          holder.dataset.state = "refining";
          status.textContent = "refining… first image in " + times[0] + " ms";
        } else {
          holder.dataset.firstMs = times[0];
          holder.dataset.refinedMs = times[times.length - 1];
          holder.dataset.state = "refined";
          status.textContent = figure.levels > 1
            ? "first image in " + times[0] + " ms, full size in " + times[times.length - 1] + " ms"
            : "drawn in " + times[0] + " ms";
        }
      });
    }

    redraw();
    return onResult;
  }
})();
