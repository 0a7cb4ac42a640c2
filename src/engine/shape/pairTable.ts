/**
 * A hash table from a pair of non-negative 32-bit integers to a non-negative integer, open
 * addressing with linear probing in typed arrays (a Map with number keys costs several times
 * more per lookup, and the merge makes one per face pair and crossing). Grows at half full.
 */
export class PairTable {
  private keys: Int32Array;
  private values: Int32Array;
  private mask: number;
  size = 0;

  constructor(expected = 1024) {
    let capacity = 1024;
    while (capacity < 2 * expected) capacity *= 2;
    this.keys = new Int32Array(2 * capacity).fill(-1);
    this.values = new Int32Array(capacity);
    this.mask = capacity - 1;
  }

  private slot(a: number, b: number): number {
    // a multiplicative mix of both halves (Knuth's golden-ratio constant, then a second odd one)
    let h = Math.imul(a, 0x9e3779b1) ^ Math.imul(b + 0x7f4a7c15, 0x85ebca77);
    h ^= h >>> 15;
    let s = h & this.mask;
    const keys = this.keys;
    while (keys[2 * s] !== -1 && (keys[2 * s] !== a || keys[2 * s + 1] !== b)) s = (s + 1) & this.mask;
    return s;
  }

  /** The value stored for (a, b), or -1. */
  get(a: number, b: number): number {
    const s = this.slot(a, b);
    return this.keys[2 * s] === -1 ? -1 : this.values[s]!;
  }

  /** Stores value for (a, b) (replacing any). */
  set(a: number, b: number, value: number): void {
    let s = this.slot(a, b);
    if (this.keys[2 * s] === -1) {
      if (2 * (this.size + 1) > this.mask + 1) { this.grow(); s = this.slot(a, b); }
      this.keys[2 * s] = a; this.keys[2 * s + 1] = b;
      this.size++;
    }
    this.values[s] = value;
  }

  private grow(): void {
    const keys = this.keys, values = this.values;
    this.keys = new Int32Array(2 * keys.length).fill(-1);
    this.values = new Int32Array(2 * values.length);
    this.mask = values.length * 2 - 1;
    for (let s = 0; s < values.length; s++) {
      if (keys[2 * s] === -1) continue;
      const t = this.slot(keys[2 * s]!, keys[2 * s + 1]!);
      this.keys[2 * t] = keys[2 * s]!; this.keys[2 * t + 1] = keys[2 * s + 1]!;
      this.values[t] = values[s]!;
    }
  }
}
