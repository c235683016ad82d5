// Opens a `celkit report` page in headless Chromium and checks what a person
// would see: every picture loaded (naturalWidth > 0, none broken), no console
// error, no request leaving the page, each seeded mistake of samples/README.md
// shown with its picture, the filters hiding and showing cards, and no
// sideways scrolling on a phone. Takes a screenshot at a desktop and a phone
// width. Prints `browser: N passed, M failed` and exits 1 on a failure.
//
//   node report_page.mjs PAGE.html samples/README.md OUT_DIR
import { chromium } from "playwright-core";
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";
import { join } from "node:path";

const [page_path, readme_path, out_dir] = process.argv.slice(2);
let passed = 0;
let failed = 0;
function check(ok, what) {
  if (ok) {
    passed += 1;
    console.log(`ok: ${what}`);
  } else {
    failed += 1;
    console.log(`FAILED: ${what}`);
  }
}

// The rows under "## Seeded mistakes": each one's code and pointer, by the
// table's own column names.
function seeded(readme) {
  const section = readme.split("## Seeded mistakes")[1] ?? "";
  const lines = section.split("\n");
  const start = lines.findIndex((l) => l.startsWith("| code"));
  const header = lines[start].split("|").map((c) => c.trim());
  const [code, pointer] = ["code", "pointer"].map((name) => header.indexOf(name));
  const rows = [];
  for (const line of lines.slice(start + 2)) {
    if (!line.startsWith("|")) break;
    const cells = line.split("|").map((c) => c.trim());
    rows.push({ code: cells[code], pointer: cells[pointer] });
  }
  return rows;
}

const mistakes = seeded(readFileSync(readme_path, "utf8"));
check(mistakes.length >= 5, `samples/README.md lists ${mistakes.length} seeded mistakes`);

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
    "--disable-component-update", "--disable-sync", "--no-first-run",
  ],
});
const url = pathToFileURL(page_path).href;

async function open(viewport) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  const outside = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("request", (r) => {
    const u = r.url();
    if (!u.startsWith("data:") && u !== url) outside.push(u);
  });
  await page.goto(url, { waitUntil: "load" });
  return { context, page, errors, outside };
}

// Desktop.
const desktop = await open({ width: 1280, height: 900 });
const { page } = desktop;
const images = await page.$$eval("img", (all) =>
  all.map((i) => ({ complete: i.complete, width: i.naturalWidth, alt: i.alt })));
check(images.length > mistakes.length, `${images.length} pictures on the page`);
const broken = images.filter((i) => !i.complete || i.width === 0);
check(broken.length === 0, `every picture loaded (broken: ${broken.map((i) => i.alt).join(", ") || "none"})`);
for (const { code, pointer } of mistakes) {
  const card = page.locator(`article.finding[data-rule="${code}"][data-pointer="${pointer}"]`);
  const count = await card.count();
  const picture = count === 1
    ? await card.locator("img").evaluate((i) => i.complete && i.naturalWidth > 0 && i.getBoundingClientRect().width > 100)
    : false;
  check(count === 1 && picture, `${code} at ${pointer} is shown with its picture`);
}
// The filters: no info without the info box; one rule alone with the picker.
await page.uncheck("input[name=severity][value=info]");
const infos = await page.$$eval("article.finding[data-severity=info]", (all) => all.filter((a) => a.offsetParent !== null).length);
check(infos === 0, "unticking info hides every info finding");
await page.check("input[name=severity][value=info]");
const first = mistakes[0].code;
await page.selectOption("#rule", first);
const shown = await page.$$eval("article.finding", (all) =>
  all.filter((a) => a.offsetParent !== null).map((a) => a.dataset.rule));
check(shown.length > 0 && shown.every((r) => r === first), `the rule picker shows only ${first}`);
await page.selectOption("#rule", "");
// The screenshots show the first mesh's findings, under the sticky filters.
async function to_first_group(p) {
  await p.evaluate(() => {
    const group = document.querySelector(".group");
    const bar = document.getElementById("filters");
    const covered = bar ? bar.getBoundingClientRect().height + 16 : 0;
    if (group) window.scrollTo(0, group.getBoundingClientRect().top + window.scrollY - covered);
  });
}
await to_first_group(page);
await page.screenshot({ path: join(out_dir, "report-desktop.png") });
await page.screenshot({ path: join(out_dir, "report-desktop-full.png"), fullPage: true });
check(desktop.errors.length === 0, `no console errors (${desktop.errors.join(" | ") || "none"})`);
check(desktop.outside.length === 0, `no request leaves the page (${desktop.outside.join(", ") || "none"})`);
await desktop.context.close();

// Phone.
const phone = await open({ width: 390, height: 844 });
const overflow = await phone.page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
check(overflow <= 1, `no sideways scrolling on a 390 px phone (${overflow} px over)`);
const narrow = await phone.page.$$eval("article.finding img", (all) =>
  all.filter((i) => i.getBoundingClientRect().right > window.innerWidth + 1).length);
check(narrow === 0, "every finding picture fits the phone's width");
await to_first_group(phone.page);
await phone.page.screenshot({ path: join(out_dir, "report-phone.png") });
check(phone.errors.length === 0, `no console errors on the phone (${phone.errors.join(" | ") || "none"})`);
await phone.context.close();

await browser.close();
console.log(`browser: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
