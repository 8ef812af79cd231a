// The browser check of the built book: every page loaded in headless Chromium from a local HTTP
// server, as a reader opens it.
//
// It fails when a page logs a console error or loads a file that is missing, an image did not
// load, TeX was left unrendered, an internal link leads to no page or no anchor, a code block
// scrolls sideways or wraps a line of up to 100 columns, or an interactive figure does not draw,
// does not draw again, differently, when a control changes, draws a render that a newer change
// superseded, or holds the page's main thread while it renders.
// A screenshot of every page and a table of each figure's times are written to the output folder.
//
// node check.mjs BOOK_DIR OUT_DIR   (Chromium from $CHROMIUM, else /usr/bin/chromium)

import { createServer } from "node:http";
import { readFile, readdir, mkdir, writeFile } from "node:fs/promises";
import { existsSync } from "node:fs";
import { extname, join, normalize } from "node:path";
import { chromium } from "playwright-core";

const [bookDir, outDir] = process.argv.slice(2);
// How many pages are checked at once; the figures' times are then those of four pages sharing
// the machine, slower than a reader's.
const CONCURRENT_PAGES = 4;
if (!bookDir || !outDir) {
  console.error("usage: node check.mjs BOOK_DIR OUT_DIR");
  process.exit(2);
}

const types = {
  ".html": "text/html", ".js": "text/javascript", ".css": "text/css", ".svg": "image/svg+xml",
  ".png": "image/png", ".woff2": "font/woff2", ".woff": "font/woff", ".ttf": "font/ttf",
  ".json": "application/json", ".wasm": "application/wasm", ".ico": "image/x-icon",
  ".txt": "text/plain",
};

// The book as a static site; a path outside it, or missing, is a 404.
const server = createServer(async (request, response) => {
  const path = normalize(decodeURIComponent(new URL(request.url, "http://x").pathname));
  // A page without an icon link (mdBook's toc.html) makes the browser ask for one.
  if (path === "/favicon.ico" && !existsSync(join(bookDir, path))) {
    response.writeHead(204);
    response.end();
    return;
  }
  const file = join(bookDir, path.endsWith("/") ? path + "index.html" : path);
  try {
    const body = await readFile(file);
    response.writeHead(200, { "content-type": types[extname(file)] ?? "application/octet-stream" });
    response.end(body);
  } catch {
    response.writeHead(404);
    response.end();
  }
});
await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });

const failures = [];
const fail = (page, what) => failures.push({ page, what });
const links = [];
const figureTimes = [];
const listingCounts = [];
await mkdir(join(outDir, "screenshots"), { recursive: true });

const pages = (await readdir(bookDir)).filter((name) => name.endsWith(".html")).sort();

async function checkPage(name) {
  const page = await context.newPage();
  page.on("console", (message) => {
    if (message.type() === "error") fail(name, `console error: ${message.text()}`);
  });
  page.on("pageerror", (error) => fail(name, `uncaught: ${error.message}`));
  page.on("response", (response) => {
    if (response.status() >= 400) fail(name, `${response.status()} for ${response.url()}`);
  });
  page.on("requestfailed", (request) => fail(name, `request failed: ${request.url()}`));
  await page.goto(`${origin}/${name}`, { waitUntil: "load" });

  const broken = await page.$$eval("img", (images) =>
    images.filter((img) => !img.complete || img.naturalWidth === 0).map((img) => img.src));
  for (const src of broken) fail(name, `image did not load: ${src}`);

  // TeX left in the text a reader sees (code listings aside).
  const rawTex = await page.evaluate(() => {
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    const found = [];
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      if (node.parentElement.closest("pre, code, .katex, script, style")) continue;
      if (/\\[(\[]/.test(node.textContent)) found.push(node.textContent.trim().slice(0, 60));
    }
    return found;
  });
  for (const tex of rawTex) fail(name, `raw TeX: ${tex}`);

  // Code at the width a reader sees: no block scrolls sideways, and a line of up to rustfmt's
  // 100 columns (the width the sources are formatted to) fits the block's width unwrapped, so
  // the listings fit by their size, not by wrapping every line. A line is measured as laid
  // out with wrapping switched off, through a range over its text.
  const listings = await page.evaluate(async (columns) => {
    await document.fonts.ready;
    const lineWidths = (block) => {
      const saved = block.style.whiteSpace;
      block.style.whiteSpace = "pre";
      const lines = [];
      const walker = document.createTreeWalker(block, NodeFilter.SHOW_TEXT);
      let range = document.createRange();
      range.setStart(block, 0);
      const close = (node, offset) => {
        range.setEnd(node, offset);
        const text = range.toString();
        lines.push({ text, columns: Array.from(text).length, width: range.getBoundingClientRect().width });
        range = document.createRange();
      };
      let last = block;
      for (let node = walker.nextNode(); node; node = walker.nextNode()) {
        for (let at = node.data.indexOf("\n"); at >= 0; at = node.data.indexOf("\n", at + 1)) {
          close(node, at);
          range.setStart(node, at + 1);
        }
        last = node;
      }
      close(last, last === block ? 0 : last.data.length);
      block.style.whiteSpace = saved;
      return lines;
    };
    const found = { blocks: 0, overflowing: 0, problems: [] };
    for (const block of document.querySelectorAll("pre, code")) {
      // Inline code wraps with its sentence and has no width of its own.
      if (getComputedStyle(block).display === "inline") continue;
      found.blocks += 1;
      // A listing is a pre's code; a pre is measured through it.
      const inner = block.tagName === "PRE" ? block.querySelector(":scope > code") : null;
      const text = inner ?? block;
      const style = getComputedStyle(text);
      const room = text.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
      const shown = (line) => `${line.columns} columns in ${Math.round(room)} px: ${line.text.trim().slice(0, 80)}`;
      if (block.scrollWidth > block.clientWidth + 1) {
        found.overflowing += 1;
        const lines = lineWidths(text);
        const first = lines.find((line) => line.width > room + 1) ??
          lines.reduce((a, b) => (b.width > a.width ? b : a));
        found.problems.push(`a code block scrolls sideways (${block.scrollWidth} px of content in ` +
          `${block.clientWidth} px), first at ${shown(first)}`);
      } else if (!inner) {
        const wrapped = lineWidths(text).find((line) => line.columns <= columns && line.width > room + 1);
        if (wrapped) found.problems.push(`a line of code wraps: ${shown(wrapped)}`);
      }
    }
    return found;
  }, 100);
  listingCounts.push({ page: name, blocks: listings.blocks, overflowing: listings.overflowing });
  for (const problem of listings.problems) fail(name, problem);

  const hrefs = await page.$$eval("a[href]", (anchors) => anchors.map((a) => a.href));
  for (const href of hrefs) {
    const url = new URL(href);
    // 404.html is served at whatever path is missing, so its links are written against the
    // site's root (a <base>); its heading's link to itself cannot resolve there, by design.
    if (url.origin === origin && name !== "404.html") links.push({ from: name, url });
  }

  // Each interactive figure (print.html repeats the chapters' and is not driven again): it
  // draws, draws again when a control changes, and the page stays responsive meanwhile. From
  // the change until the figure is refined, the browser's long-task entries give the longest
  // task the main thread ran, which must stay under MAX_TASK_MS: 200 ms is the Web's bound for
  // an interaction to be answered "good" (Interaction to Next Paint), and a level rendered on
  // the main thread is one task of its whole render, seconds at full size. A timer set every
  // 10 ms notes how late it runs too, for the table: that wait also counts the time the page's
  // threads wait for the machine's cores, which four pages and their renders on two cores
  // (and whatever else runs there) stretch past 200 ms now and then, so it is not asserted.
  const MAX_TASK_MS = 200;
  const holders = name === "print.html" ? [] : await page.$$(".drt-figure");
  for (const holder of holders) {
    const id = await holder.getAttribute("data-figure");
    // Sets a control (to `next`, else to another of its values) as a reader would, with the
    // main thread's watch started first; returns the value shown and the one it replaced.
    const change = (input, next) => holder.evaluate((h, { input, next }) => {
      if (!h.mainThreadWatch?.running) {
        const watch = { running: true, last: performance.now(), longest: 0, longestTask: 0 };
        watch.tasks = new PerformanceObserver((list) => {
          for (const task of list.getEntries()) watch.longestTask = Math.max(watch.longestTask, task.duration);
        });
        watch.tasks.observe({ type: "longtask" });
        const tick = () => {
          if (!watch.running) return;
          const now = performance.now();
          watch.longest = Math.max(watch.longest, now - watch.last);
          watch.last = now;
          setTimeout(tick, 10);
        };
        setTimeout(tick, 10);
        h.mainThreadWatch = watch;
      }
      const select = input.tagName === "SELECT";
      const previous = select ? input.selectedIndex : input.value;
      if (select) {
        input.selectedIndex = next ?? (input.selectedIndex + 1) % input.options.length;
      } else {
        input.value = next ?? (Number(input.value) === Number(input.max) ? input.min : input.max);
      }
      input.dispatchEvent(new Event("input"));
      return { shown: select ? input.options[input.selectedIndex].text : input.value, previous };
    }, { input, next });
    // Waits until the figure's state is one of `states`, failing on a state of failure.
    const reached = (states) => holder.evaluate((h, states) => new Promise((resolve, reject) => {
      const start = performance.now();
      const poll = () => {
        if (states.includes(h.dataset.state)) resolve();
        else if (["error", "unavailable", "unknown"].includes(h.dataset.state)) reject(new Error(h.textContent));
        else if (performance.now() - start > 120000) reject(new Error(`not ${states.join(" or ")} in 120 s`));
        else setTimeout(poll, 20);
      };
      poll();
    }), states);
    const refined = async () => {
      await reached(["refined"]);
      return holder.evaluate((h) => {
        const canvas = h.querySelector("canvas");
        const data = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
        let hash = 2166136261;
        let lit = 0;
        for (let i = 0; i < data.length; i += 1) {
          hash = Math.imul(hash ^ data[i], 16777619) >>> 0;
          if (i % 4 !== 3 && data[i] > 0) lit += 1;
        }
        let gap = null;
        let task = null;
        const watch = h.mainThreadWatch;
        if (watch?.running) {
          watch.running = false;
          gap = Math.round(Math.max(watch.longest, performance.now() - watch.last));
          for (const entry of watch.tasks.takeRecords()) watch.longestTask = Math.max(watch.longestTask, entry.duration);
          watch.tasks.disconnect();
          task = Math.round(watch.longestTask);
        }
        return { hash, lit, gap, task, first: Number(h.dataset.firstMs), refinedMs: Number(h.dataset.refinedMs) };
      });
    };
    const record = (change, result) => {
      figureTimes.push({ page: name, figure: id, change, first: result.first, refined: result.refinedMs, gap: result.gap, task: result.task });
      if (result.task !== null && result.task >= MAX_TASK_MS) {
        fail(name, `${id}: a task held the main thread for ${result.task} ms during the render after ${change}`);
      }
    };
    try {
      const initial = await refined();
      if (initial.lit === 0) fail(name, `${id} drew a black canvas`);
      record("opening values", initial);
      const controls = await holder.$$(".drt-figure-controls select, .drt-figure-controls input");
      let last = initial;
      for (const [index, control] of controls.entries()) {
        const { shown } = await change(control);
        last = await refined();
        record(`control ${index + 1} → ${shown}`, last);
        if (last.hash === initial.hash) fail(name, `${id}: control ${index + 1} changed nothing on the canvas`);
      }
      // A change made while a render runs supersedes it: the first control is moved, and moved
      // back once the moved value's first image is shown, while its finer levels are still to
      // come; what is drawn in the end is the picture of the values restored, as before.
      if (controls.length > 0) {
        const { previous } = await change(controls[0]);
        await reached(["refining", "refined"]);
        const { shown } = await change(controls[0], previous);
        const back = await refined();
        record(`control 1 → ${shown}, during a render`, back);
        if (back.hash !== last.hash) {
          fail(name, `${id}: control 1 moved back during a render did not restore the picture (a stale render drawn?)`);
        }
      }
    } catch (error) {
      fail(name, `${id} did not draw: ${error.message}`);
    }
  }

  await page.screenshot({
    path: join(outDir, "screenshots", name.replace(/\.html$/, ".png")),
    fullPage: name !== "print.html",
  });
  await page.close();
}

// A page spends most of its time waiting (for its load, a figure's render, a screenshot), so
// several are checked at once, each by one worker taking the next page in line. What they report
// is put back in the pages' order afterwards.
const queue = [...pages];
await Promise.all(Array.from({ length: CONCURRENT_PAGES }, async () => {
  for (let name = queue.shift(); name !== undefined; name = queue.shift()) await checkPage(name);
}));
const byPage = (a, b) => pages.indexOf(a.page) - pages.indexOf(b.page);
failures.sort(byPage);
figureTimes.sort(byPage);

// Internal links: the page exists, and so does the anchor.
const ids = new Map();
for (const { from, url } of links) {
  const path = decodeURIComponent(url.pathname).replace(/\/$/, "/index.html");
  const file = join(bookDir, path);
  if (!existsSync(file)) {
    fail(from, `link to a missing page: ${url.pathname}`);
    continue;
  }
  if (url.hash.length > 1 && file.endsWith(".html")) {
    if (!ids.has(file)) {
      const html = await readFile(file, "utf8");
      ids.set(file, new Set(Array.from(html.matchAll(/\sid="([^"]+)"/g), (m) => m[1])));
    }
    if (!ids.get(file).has(decodeURIComponent(url.hash.slice(1)))) {
      fail(from, `link to a missing anchor: ${url.pathname}${url.hash}`);
    }
  }
}

await browser.close();
server.close();

// The main thread's longest task counts only those of 50 ms or more (the browser's long tasks).
const table = ["| figure | change | first image (ms) | full size (ms) | longest main-thread task (ms) | longest timer wait (ms) |",
  "|---|---|---:|---:|---:|---:|",
  ...figureTimes.map((t) => `| ${t.figure} | ${t.change} | ${t.first} | ${t.refined} | ` +
    `${t.task === null ? "–" : t.task < 50 ? "< 50" : t.task} | ${t.gap ?? "–"} |`)].join("\n");
await writeFile(join(outDir, "figure-times.md"), table + "\n");
const blocks = listingCounts.reduce((sum, c) => sum + c.blocks, 0);
const overflowing = listingCounts.reduce((sum, c) => sum + c.overflowing, 0);
console.log(`${pages.length} pages, ${links.length} internal links, ` +
  `${new Set(figureTimes.map((t) => t.figure)).size} interactive figures, ` +
  `${blocks} code blocks, ${overflowing} of them scrolling sideways`);
console.log(table);
if (failures.length > 0) {
  console.error(`\n${failures.length} problems:\n` + failures.map((f) => `  ${f.page}: ${f.what}`).join("\n"));
  process.exit(1);
}
