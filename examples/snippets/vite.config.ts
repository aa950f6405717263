// vite.config.ts: morphs are blended at build time, and cached, by shapeblend/vite.
import { defineConfig } from 'vite';
import shapeblend from 'shapeblend/vite';

export default defineConfig({
  plugins: [shapeblend({ options: { travel: 1 } })],
});
