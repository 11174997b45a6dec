import { chromium } from 'playwright';
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader'] });
const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
await page.goto('http://localhost:4181/slides/yaw-pitch-roll/?alpha=30&beta=-20&gamma=15');
await page.waitForFunction(() => window.gimbalRigTest?.ringHandle(0, 0) != null);
const box = await page.locator('.stage-canvas').boundingBox();
for (const k of [0,1,2]) {
  const p = await page.evaluate((k) => window.gimbalRigTest.ringHandle(k, 0), k);
  console.log(k, p);
}
const p = await page.evaluate(() => window.gimbalRigTest.ringHandle(0, 0));
await page.mouse.move(box.x + p.x, box.y + p.y);
await page.mouse.down();
for (let i=1;i<=10;i++) { const q = await page.evaluate((t) => window.gimbalRigTest.ringHandle(0, t), 0.04*i); await page.mouse.move(box.x+q.x, box.y+q.y); }
await page.mouse.up();
console.log(await page.locator('.ring-slider .angle-number').evaluateAll(e => e.map(x=>x.value)));
await page.screenshot({path:'/tmp/gimbal/dbg.png'});
await browser.close();
