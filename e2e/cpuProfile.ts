import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

/**
 * A V8 CPU profile (the DevTools protocol's Profiler.stop) summarized by function: self and
 * total time, mapped from the minified production build back to the original source through
 * the build's source maps (vite builds them next to each bundle in dist/assets).
 */

interface CallFrame { functionName: string; url: string; lineNumber: number; columnNumber: number }
interface ProfileNode { id: number; callFrame: CallFrame; children?: number[] }
export interface CpuProfile { nodes: ProfileNode[]; startTime: number; endTime: number; samples?: number[]; timeDeltas?: number[] }

export interface Hotspot {
  /** Original function name (or the minified one when it cannot be found). */
  readonly name: string;
  /** Original file and line, e.g. src/document/evaluate/path.ts:102. */
  readonly where: string;
  readonly selfMs: number;
  readonly totalMs: number;
}

// ---------------------------------------------------------------- source maps

const BASE64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
const DIGIT = new Map([...BASE64].map((c, i) => [c, i]));

interface RawMap { sources: string[]; sourcesContent?: (string | null)[]; names: string[]; mappings: string }
/** Per generated line: flat segments [generatedColumn, source, line, column, name (-1: none)]. */
interface DecodedMap { raw: RawMap; lines: Int32Array[] }

function decodeMappings(mappings: string): Int32Array[] {
  const lines: Int32Array[] = [];
  let source = 0, line = 0, column = 0, name = 0;
  for (const text of mappings.split(';')) {
    const segments: number[] = [];
    let generated = 0;
    for (const segment of text.split(',')) {
      if (!segment) continue;
      const values: number[] = [];
      let value = 0, shift = 0;
      for (const c of segment) {
        const digit = DIGIT.get(c)!;
        value += (digit & 31) << shift;
        if (digit & 32) shift += 5;
        else {
          values.push(value & 1 ? -(value >>> 1) : value >>> 1);
          value = 0;
          shift = 0;
        }
      }
      generated += values[0]!;
      if (values.length >= 4) {
        source += values[1]!;
        line += values[2]!;
        column += values[3]!;
        if (values.length >= 5) name += values[4]!;
        segments.push(generated, source, line, column, values.length >= 5 ? name : -1);
      }
    }
    lines.push(Int32Array.from(segments));
  }
  return lines;
}

export class SourceMaps {
  private readonly maps = new Map<string, DecodedMap | null>();
  constructor(private readonly distDir: string) {}

  private mapFor(url: string): DecodedMap | null {
    if (this.maps.has(url)) return this.maps.get(url)!;
    let decoded: DecodedMap | null = null;
    const path = url.replace(/^https?:\/\/[^/]+\//, '').split(/[?#]/)[0]!;
    const file = join(this.distDir, `${path}.map`);
    if (path && existsSync(file)) {
      const raw = JSON.parse(readFileSync(file, 'utf8')) as RawMap;
      decoded = { raw, lines: decodeMappings(raw.mappings) };
    }
    this.maps.set(url, decoded);
    return decoded;
  }

  /** The original place of a generated position (0-based line and column), with the original function's name when found. */
  lookup(url: string, line: number, column: number): { file: string; line: number; name: string | null } | null {
    const map = this.mapFor(url);
    const segments = map?.lines[line];
    if (!map || !segments || segments.length === 0) return null;
    // the last segment at or before the column
    let lo = 0, hi = segments.length / 5 - 1, found = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (segments[mid * 5]! <= column) {
        found = mid;
        lo = mid + 1;
      } else hi = mid - 1;
    }
    if (found < 0) found = 0;
    const source = segments[found * 5 + 1]!, originalLine = segments[found * 5 + 2]!, originalColumn = segments[found * 5 + 3]!;
    const file = map.raw.sources[source]!.replace(/^(\.\.\/)+/, '').replace(/^.*?\/node_modules\//, 'node_modules/');
    const content = map.raw.sourcesContent?.[source] ?? null;
    return { file, line: originalLine + 1, name: content ? enclosingName(content, originalLine, originalColumn) : null };
  }
}

/**
 * The name a function at (line, column) of `source` goes by, read off its line (no parser):
 * a declared function or method there, else the const or property it is assigned to
 * (`evaluatePath = memoize((path) =>` is evaluatePath), else the JSX attribute or the call
 * it is passed to (`map(callback)`).
 */
function enclosingName(source: string, line: number, column: number): string | null {
  const text = source.split('\n')[line] ?? '';
  const before = text.slice(0, column).trimEnd();
  const after = text.slice(column);
  const keywords = new Set(['if', 'for', 'while', 'switch', 'return', 'function', 'catch', 'with']);
  const declared = /^(?:async\s+)?function\s*\*?\s*([\w$]+)/.exec(after)
    ?? (/function\s*\*?$/.test(before) ? /^([\w$]+)/.exec(after) : null)
    ?? /^(?:(?:static|get|set|async)\s+)*([\w$]+)\s*(?:<[^>]*>)?\s*\([^()]*\)\s*(?::[^{]+)?\{/.exec(after);
  if (declared && !keywords.has(declared[1]!)) return declared[1]!;
  const call = /^(?:[\w$]+\.)*([\w$]+)\s*\(\s*(?:async\s*)?(?:\(|[\w$]+\s*=>|function)/.exec(after);
  const constant = /(?:const|let|var)\s+([\w$]+)\s*(?::[^=]+)?=\s*$/.exec(before);
  if (call && !keywords.has(call[1]!)) return constant ? constant[1]! : `${call[1]}(callback)`;
  const assigned = /(?:const|let|var)\s+([\w$]+)\s*(?::[^=]+)?=[^=]*$/.exec(before) ?? /([\w$]+)\s*:\s*(?:async\s*)?$/.exec(before)
    ?? /([\w$]+)\s*=\s*(?:async\s*)?$/.exec(before);
  if (assigned) return assigned[1]!;
  const attribute = /([\w$]+)=\{\s*$/.exec(before);
  if (attribute) return `${attribute[1]} handler`;
  const callee = /([\w$]+)\s*\(\s*(?:[^()]*,\s*)?$/.exec(before);
  if (callee && !keywords.has(callee[1]!)) return `${callee[1]}(callback)`;
  return null;
}

// ---------------------------------------------------------------- summary

const META = new Set(['(idle)', '(program)', '(garbage collector)', '(root)']);

/**
 * Self and total time per function (ms per `per`, e.g. per pointer move), heaviest self
 * first. Total counts a sample once per function however often it recurses. Meta nodes
 * ((program), (garbage collector)) are kept under their own names; (idle) is dropped.
 */
export function summarizeProfile(profile: CpuProfile, maps: SourceMaps, per = 1): {
  hotspots: Hotspot[]; byArea: { area: string; selfMs: number }[]; byFile: { file: string; selfMs: number }[]; busyMs: number;
} {
  const nodes = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map<number, number>();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const keyCache = new Map<number, { key: string; name: string; where: string; file: string }>();
  const keyOf = (id: number) => {
    let k = keyCache.get(id);
    if (k) return k;
    const f = nodes.get(id)!.callFrame;
    if (META.has(f.functionName) || !f.url) {
      const name = f.functionName || '(anonymous)';
      k = { key: `${name}@${f.url}`, name, where: f.url ? f.url.replace(/^https?:\/\/[^/]+\//, '') : '(native)', file: f.url ? 'other' : '(native / meta)' };
    } else {
      const original = maps.lookup(f.url, f.lineNumber, f.columnNumber);
      const where = original ? `${original.file}:${original.line}` : `${f.url.replace(/^https?:\/\/[^/]+\//, '')}:${f.lineNumber + 1}:${f.columnNumber + 1}`;
      const name = original?.name ?? (f.functionName || '(anonymous)');
      k = { key: where, name, where, file: original?.file ?? f.url };
    }
    keyCache.set(id, k);
    return k;
  };
  const self = new Map<string, number>(), total = new Map<string, number>(), info = new Map<string, { name: string; where: string; file: string }>();
  const byFile = new Map<string, number>();
  let busy = 0;
  const samples = profile.samples ?? [], deltas = profile.timeDeltas ?? [];
  for (let i = 0; i < samples.length; i++) {
    // a sample's time is the gap to the next sample
    const ms = (deltas[i + 1] ?? deltas[i] ?? 0) / 1000;
    const id = samples[i]!;
    const leaf = keyOf(id);
    if (leaf.name === '(idle)') continue;
    busy += ms;
    self.set(leaf.key, (self.get(leaf.key) ?? 0) + ms);
    byFile.set(leaf.file, (byFile.get(leaf.file) ?? 0) + ms);
    const seen = new Set<string>();
    for (let at: number | undefined = id; at !== undefined; at = parent.get(at)) {
      const k = keyOf(at);
      if (k.name === '(root)' || seen.has(k.key)) continue;
      seen.add(k.key);
      info.set(k.key, k);
      total.set(k.key, (total.get(k.key) ?? 0) + ms);
    }
  }
  const hotspots = [...total.keys()].map((key) => ({
    name: info.get(key)!.name, where: info.get(key)!.where,
    selfMs: (self.get(key) ?? 0) / per, totalMs: total.get(key)! / per,
  })).sort((a, b) => b.selfMs - a.selfMs);
  // by area: a package under node_modules, a folder of src (two levels), or native
  const byArea = new Map<string, number>();
  for (const [file, ms] of byFile) {
    const area = file.startsWith('node_modules/') ? file.split('/').slice(0, 2).join('/')
      : file.startsWith('src/') ? file.split('/').slice(0, 3).join('/').replace(/\.tsx?$/, '') : file;
    byArea.set(area, (byArea.get(area) ?? 0) + ms);
  }
  return {
    hotspots,
    byArea: [...byArea].map(([area, ms]) => ({ area, selfMs: ms / per })).sort((a, b) => b.selfMs - a.selfMs),
    byFile: [...byFile].map(([file, ms]) => ({ file, selfMs: ms / per })).sort((a, b) => b.selfMs - a.selfMs),
    busyMs: busy / per,
  };
}
