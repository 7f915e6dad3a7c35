// Debian's Chromium under puppeteer-core, as this machine allows it: headless, no sandbox
// (root), WebGL 2 through SwiftShader, no background connections (the network is closed),
// a fresh profile. puppeteer-core never downloads a browser.
import { createRequire } from 'node:module';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const require = createRequire(path.join(root, 'tools/viewer/package.json'));
const puppeteer = require('puppeteer-core');

export async function launchChromium() {
  const userDataDir = mkdtempSync(path.join(tmpdir(), 'semiwave-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    userDataDir,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--window-size=1024,768'],
  });
  const close = browser.close.bind(browser);
  browser.close = async () => {
    await close();
    rmSync(userDataDir, { recursive: true, force: true });
  };
  return browser;
}
