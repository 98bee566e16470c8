// Serves the repository with http-server on a free loopback port and opens Debian's Chromium.
import { spawn } from 'node:child_process';
import net from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const shared = path.resolve(root, '../shared/data');

function freePort() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
    server.on('error', reject);
  });
}

async function waitForServer(url, deadline) {
  while (Date.now() < deadline) {
    try {
      if ((await fetch(url)).ok) return;
    } catch {}
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`server at ${url} did not start`);
}

/** Starts the static server and the browser; returns { page, url, requests, close }. */
export async function openPage() {
  const port = await freePort();
  const server = spawn(path.join(root, 'node_modules/.bin/http-server'), [root, '-a', '127.0.0.1', '-p', String(port), '-c-1', '-s'], { stdio: 'ignore' });
  const url = `http://127.0.0.1:${port}/`;
  await waitForServer(url, Date.now() + 15000);
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--disable-background-networking',
      '--disable-component-update', '--no-first-run', '--disable-sync', '--disable-quic'],
  });
  const context = await browser.newContext({ viewport: { width: 1200, height: 800 }, acceptDownloads: true });
  const page = await context.newPage();
  const requests = [];
  const errors = [];
  page.on('request', (r) => requests.push(r.url()));
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  const close = async () => {
    await browser.close();
    server.kill();
  };
  return { page, url, requests, errors, close };
}

/** `status(text, timeout)` for `page`: waits for its status to say `text`; fails with the page's
 *  alert if it says something else first. */
export function statusWaiter(page) {
  return async (text, timeout = 300000) => {
    const said = page.getByRole('status').filter({ hasText: text });
    const alert = page.getByRole('alert');
    await Promise.race([said.waitFor({ timeout }), alert.waitFor({ timeout })]);
    if (await alert.isVisible()) throw new Error(`waiting for "${text}", the page says: ${await alert.textContent()}`);
  };
}
