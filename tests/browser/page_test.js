// The gateway's page in a real headless Chromium (Debian's /usr/bin/chromium, driven by puppeteer-core): it loads
// with no console errors; the live counters rise while contimo-load runs; an IK typed into the form shows what
// `contimo --local` gives; a plan draws and animates; a workspace job's progress bar reaches 100 % and a second
// job is cancelled from the page. Screenshots go to the artefact folder.
//   node page_test.js URL ARTEFACT_DIR CONTIMO CONTIMO_LOAD DOMAIN
'use strict';
const { execFileSync, spawn } = require('child_process');
const fs = require('fs');
const path = require('path');
const puppeteer = require('puppeteer-core');

const [url, artefacts, contimo, load, domain] = process.argv.slice(2);
const failures = [];
const check = (ok, what) => { console.log((ok ? 'ok   ' : 'FAIL ') + what); if (!ok) failures.push(what); };
const sleep = ms => new Promise(r => setTimeout(r, ms));

async function main() {
  fs.mkdirSync(artefacts, { recursive: true });
  const browser = await puppeteer.launch({
    executablePath: process.env.CONTIMO_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run', '--no-default-browser-check'],
  });
  const deadline = setTimeout(() => { console.log('FAIL the browser test took over 90 s'); process.exit(1); }, 90000);
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 2000 });
    const errors = [];
    page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', e => errors.push(String(e)));
    page.on('requestfailed', r => errors.push('request failed: ' + r.url()));
    const shot = name => page.screenshot({ path: path.join(artefacts, name + '.png'), fullPage: true });

    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => document.querySelector('#conn').textContent === 'live', { timeout: 10000 });
    await page.waitForFunction(() => document.querySelectorAll('#ik-robot option').length >= 2, { timeout: 10000 });
    check(true, 'the page loads and its event stream is live');
    await shot('01-loaded');

    // Live counters while contimo-load runs (bounded: 6 s, 20000 requests at most).
    const received = () => page.$eval('.tile[data-key="received"] b', b => Number(b.textContent));
    const before = await received();
    const runner = spawn(load, ['--domain', domain, '--clients', '2', '--requests', '20000', '--duration', '6',
                                '--mix', 'ik=1'], { stdio: 'ignore' });
    await sleep(4000);
    const during = await received();
    const rate = await page.evaluate(() => {
      const h = state.history[state.history.length - 1];
      return h && h.rates.ik ? h.rates.ik : 0;
    });
    check(during > before + 100, `the received counter rises under load (${before} -> ${during})`);
    check(rate > 10, `the ik rate is on the chart (${rate.toFixed(0)} requests/s)`);
    await shot('02-under-load');
    await new Promise(r => (runner.exitCode !== null ? r() : runner.on('exit', r)));

    // IK typed into the form, against `contimo --local`.
    await page.select('#ik-robot', 'cdr');
    await page.$eval('#ik-pose', e => (e.value = ''));
    await page.type('#ik-pose', '0.075,0,-0.175');
    await page.click('#ik-solve');
    await page.waitForSelector('#ik-actuation', { timeout: 10000 });
    const shown = await page.$eval('#ik-actuation', e => e.textContent);
    const local = JSON.parse(execFileSync(contimo, ['--local', '--json', 'ik', '--robot', 'cdr', '--position', '0.075,0,-0.175']));
    const want = local.actuation.map(n => n.toFixed(6)).join(', ');
    check(shown === want, `the IK answer is contimo --local's (${shown} vs ${want})`);
    await shot('03-ik');
    // A refused target says why.
    await page.$eval('#ik-pose', e => (e.value = '1,0,-0.175'));
    await page.click('#ik-solve');
    await page.waitForFunction(() => document.querySelector('#ik-status')?.textContent === 'unreachable', { timeout: 10000 });
    check(true, 'a target beyond reach shows "unreachable"');

    // A plan draws and animates.
    await page.select('#plan-robot', 'planar');
    await page.type('#plan-circle', '0,0,0.05');
    await page.click('#plan-go');
    await page.waitForSelector('#plan-result', { timeout: 15000 });
    const planText = await page.$eval('#plan-result', e => e.textContent);
    check(planText.startsWith('ok'), 'the circle plans: ' + planText);
    const s1 = await page.$eval('#plan-view', c => Number(c.dataset.sample));
    await sleep(700);
    const s2 = await page.$eval('#plan-view', c => Number(c.dataset.sample));
    check(s1 !== s2, `the plan animates (sample ${s1} -> ${s2})`);
    await shot('04-plan');
    // A refused plan says why (the planar paper's line into a singularity).
    await page.$eval('#plan-circle', e => (e.value = ''));
    await page.type('#plan-line', '0,0,-0.5:-0.09,0,-0.5');
    await page.click('#plan-go');
    await page.waitForFunction(() => document.querySelector('#plan-result')?.classList.contains('refused'), { timeout: 15000 });
    const refusal = await page.$eval('#plan-result', e => e.textContent);
    check(refusal.startsWith('singular'), 'a refused plan says why: ' + refusal);
    await shot('04b-plan-refused');

    // A workspace job to 100 %, then one cancelled from the page.
    const jobStarts = async (robot, resolution) => {
      await page.select('#job-form select[name=robot]', robot);
      await page.$eval('#job-form input[name=resolution]', (e, v) => (e.value = v), resolution);
      const n = await page.$$eval('#jobs tbody tr', r => r.length);
      await page.click('#job-start');
      await page.waitForFunction(k => document.querySelectorAll('#jobs tbody tr').length > k, { timeout: 10000 }, n);
      return page.$eval('#jobs tbody tr', r => r.id);  // newest first
    };
    const done = await jobStarts('planar', '0.003');
    await page.waitForFunction(id => document.querySelector(`#${id} .bar`)?.dataset.progress === '100' &&
                                     document.querySelector(`#${id}`).dataset.state === 'completed', { timeout: 30000 }, done);
    check(true, `workspace job ${done} reaches 100 %`);
    await page.waitForSelector('#job-picture img', { timeout: 10000 });
    await shot('05-job-done');
    const slow = await jobStarts('cdr', '0.0045');
    await page.waitForSelector(`#${slow} button.cancel`, { timeout: 10000 });
    await page.click(`#${slow} button.cancel`);
    await page.waitForFunction(id => document.querySelector(`#${id}`)?.dataset.state === 'cancelled', { timeout: 10000 }, slow);
    check(true, `workspace job ${slow} is cancelled from the page`);
    await shot('06-job-cancelled');

    check(errors.length === 0, 'no console errors' + (errors.length ? ': ' + errors.join(' | ') : ''));
  } finally {
    clearTimeout(deadline);
    await browser.close();
  }
}

main().then(() => process.exit(failures.length ? 1 : 0), e => { console.log('FAIL ' + (e.stack || e)); process.exit(1); });
