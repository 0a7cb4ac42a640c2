/** Typed arrays that grow by doubling, for walks whose length is known only at their end. */

export class GrowingInts {
  private data = new Int32Array(64);
  length = 0;
  push(value: number): void {
    if (this.length === this.data.length) {
      const bigger = new Int32Array(this.data.length * 2);
      bigger.set(this.data);
      this.data = bigger;
    }
    this.data[this.length++] = value;
  }
  clear(): void { this.length = 0; }
  /** The values so far (a view: valid until the next push). */
  view(): Int32Array { return this.data.subarray(0, this.length); }
}

export class GrowingFloats {
  private data = new Float64Array(192);
  length = 0;
  /** Appends a point (3 numbers). */
  push3(x: number, y: number, z: number): void {
    if (this.length + 3 > this.data.length) {
      const bigger = new Float64Array(this.data.length * 2);
      bigger.set(this.data);
      this.data = bigger;
    }
    const d = this.data, o = this.length;
    d[o] = x; d[o + 1] = y; d[o + 2] = z;
    this.length += 3;
  }
  /** Drops the last point when it repeats the one before exactly. */
  dropRepeat(): void {
    const d = this.data, o = this.length - 3;
    if (o >= 3 && d[o] === d[o - 3] && d[o + 1] === d[o - 2] && d[o + 2] === d[o - 1]) this.length -= 3;
  }
  clear(): void { this.length = 0; }
  /** The numbers so far (a view: valid until the next push). */
  view(): Float64Array { return this.data.subarray(0, this.length); }
}
