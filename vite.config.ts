import { defineConfig } from 'vite';
import react from '@vitejs/plugin-react';

export default defineConfig({
  plugins: [react()],
  server: { host: '127.0.0.1', port: 5173, strictPort: true },
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
  build: {
    outDir: 'dist',
    sourcemap: true,
    // which files each page loads, for scripts/sizes.mjs
    manifest: true,
    chunkSizeWarningLimit: 1500,
    // the editor, and host pages that embed it as <inbetween-editor>: one editor, and two
    // editors with a player (the page the browser tests serve under a strict CSP)
    rollupOptions: { input: { editor: 'index.html', widget: 'widget.html', embed: 'embed.html' } },
  },
});
