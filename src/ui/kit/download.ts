/** Hands `content` (text, or the bytes of a binary file) to the browser as a file download named `file`. */
export function download(content: string | ArrayBuffer, file: string, type: string): void {
  const url = URL.createObjectURL(new Blob([content], { type }));
  const link = document.createElement('a');
  link.href = url;
  link.download = file;
  link.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** A name safe to use in a file name (letters, digits, '.', '-', '_'). */
export function fileBase(name: string, fallback: string): string {
  return (name || fallback).replace(/[^\w.-]+/g, '_');
}
