// A local projection (no map tiles): metres east and north of an origin, an
// equirectangular approximation that is exact enough over a mission area (kilometres).
const kEarthRadius = 6371008.8;
const kRad = Math.PI / 180;

export class LocalProjection {
  constructor(lat0, lon0) {
    this.lat0 = lat0;
    this.lon0 = lon0;
    this.cos0 = Math.cos(lat0 * kRad);
  }
  // [x, y] in metres, y down (SVG): north is up.
  project(lat, lon) {
    return [(lon - this.lon0) * kRad * kEarthRadius * this.cos0, -(lat - this.lat0) * kRad * kEarthRadius];
  }
  // The inverse: [lat, lon] of a point [x, y] in metres.
  unproject(x, y) {
    return [this.lat0 - y / (kRad * kEarthRadius), this.lon0 + x / (kRad * kEarthRadius * this.cos0)];
  }
}

// The largest 1, 2 or 5 times a power of ten that is at most `value`.
export function niceBelow(value) {
  const p = 10 ** Math.floor(Math.log10(value));
  for (const m of [5, 2, 1]) if (m * p <= value) return m * p;
  return p;
}

export function formatMetres(m) {
  return m >= 1000 ? `${+(m / 1000).toFixed(2)} km` : `${Math.round(m)} m`;
}
