// Collision pairs in danger, from the signals a collision_avoidance term publishes when the scenario logs
// them (docs/collision.md): `<term>.distance_<pair>`, the closest points `<term>.witness_a_<pair>_x/y/z` and
// `<term>.witness_b_<pair>_x/y/z`, and `<term>.zone_margin`, `<term>.zone_influence`. A pair closer than its
// term's influence distance (where the term's damper brakes it) is drawn as the segment between its closest
// points, red at the margin and inside it, amber at the influence distance, with a label naming it; a list
// names the closest ones, closest first.
import * as THREE from 'three';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';

export const NEAR = 0xe53935;  // at the margin and inside it
const FAR = 0xffb300;  // at the influence distance
const LINE_PX = 3;
const XYZ = ['x', 'y', 'z'];

// Per term that logs the four signals: its margin and influence columns and, per pair, the label and the
// columns of the distance and of both witness points.
export function pairSets(log) {
  const sets = [];
  for (const c of log.columns) {
    if (!c.quantity.endsWith('.distance') || !c.name.startsWith(`${c.quantity}_`)) continue;
    const term = c.quantity.slice(0, -'.distance'.length);
    const label = c.name.slice(c.quantity.length + 1);
    const point = (side) => XYZ.map((k) => `${term}.witness_${side}_${label}_${k}`);
    const names = [...point('a'), ...point('b'), `${term}.zone_margin`, `${term}.zone_influence`];
    if (!names.every((n) => log.has(n))) continue;
    let set = sets.find((s) => s.term === term);
    if (!set) {
      set = { term, margin: log.column(`${term}.zone_margin`), influence: log.column(`${term}.zone_influence`), pairs: [] };
      sets.push(set);
    }
    const columns = (side) => point(side).map((n) => log.column(n));
    set.pairs.push({ label, distance: log.column(c.name), a: columns('a'), b: columns('b') });
  }
  return sets;
}

function segment() {
  const material = new LineMaterial({ color: FAR, linewidth: LINE_PX, depthTest: false, transparent: true });
  const line = new LineSegments2(new LineSegmentsGeometry(), material);
  line.renderOrder = 11;  // over the robot: the closest points are often inside a limb's silhouette
  line.frustumCulled = false;
  line.ends = new Float32Array(6);
  const tag = document.createElement('div');
  tag.className = 'pair-label';
  line.label = new CSS2DObject(tag);
  line.label.center.set(0, 1);  // beside the segment's middle, up and to the right: not over the segment
  line.add(line.label);
  return line;
}

export class PairLines {
  // `listed`: how many of the closest pairs the list names.
  constructor(group, log, list, listed) {
    this.sets = pairSets(log);
    this.list = list;
    this.listed = listed;
    this.list.hidden = this.sets.length === 0;
    this.lines = this.sets.map((set) => set.pairs.map(() => {
      const line = segment();
      group.add(line);
      return line;
    }));
    this.inDanger = [];
  }

  // Draws the pairs in danger at row r and lists them, closest first.
  update(r) {
    this.inDanger = [];
    this.sets.forEach((set, s) => set.pairs.forEach((pair, p) => {
      const line = this.lines[s][p];
      const d = pair.distance[r];
      const [margin, influence] = [set.margin[r], set.influence[r]];
      line.visible = d < influence && [...pair.a, ...pair.b].every((x) => Number.isFinite(x[r]));
      if (!line.visible) return;
      XYZ.forEach((_, k) => { line.ends[k] = pair.a[k][r]; line.ends[3 + k] = pair.b[k][r]; });
      line.geometry.setPositions(line.ends);
      const near = Math.min(1, Math.max(0, (d - margin) / (influence - margin)));
      const colour = new THREE.Color(NEAR).lerp(new THREE.Color(FAR), near);
      line.material.color.copy(colour);
      line.label.position.set(...XYZ.map((_, k) => (line.ends[k] + line.ends[3 + k]) / 2));
      line.label.element.textContent = `${pair.label} ${(100 * d).toFixed(1)} cm`;
      line.label.element.style.borderColor = `#${colour.getHexString()}`;
      this.inDanger.push({ term: set.term, pair: pair.label, distance: d, colour: `#${colour.getHexString()}`, line });
    }));
    this.inDanger.sort((x, y) => x.distance - y.distance);
    this.list.innerHTML = this.listing(r);
  }

  // Per term its margin and influence distance, then its pairs in danger with their distance.
  listing(r) {
    const cm = (x) => (100 * x).toFixed(1);
    const listed = this.inDanger.slice(0, this.listed);
    const terms = this.sets.filter((set) => listed.some((e) => e.term === set.term)).map((set) => {
      const pairs = listed.filter((e) => e.term === set.term)
        .map((e) => `<br><i style="background:${e.colour}"></i>${e.pair} ${cm(e.distance)} cm`);
      return `<br><span class="dim">${set.term} · margin ${cm(set.margin[r])} · influence ${cm(set.influence[r])} cm</span>${pairs.join('')}`;
    });
    const more = this.inDanger.length - listed.length;
    return `<b>collision pairs in danger</b>${terms.join('') || '<br>none'}${more > 0 ? `<br>and ${more} more` : ''}`;
  }

  // Hides each label that would cover the label of a closer pair (the list still names that pair). Called
  // after the labels are placed for the frame.
  declutter() {
    const kept = [];
    for (const { line } of this.inDanger) {
      const tag = line.label.element;
      tag.style.visibility = '';
      const box = tag.getBoundingClientRect();
      if (kept.some((k) => box.left < k.right && k.left < box.right && box.top < k.bottom && k.top < box.bottom)) tag.style.visibility = 'hidden';
      else kept.push(box);
    }
  }

  // The pairs drawn at the current row, with the end points of their drawn segments (read back by the tests).
  drawn() {
    return this.inDanger.map(({ term, pair, distance, line }) => {
      const start = line.geometry.attributes.instanceStart;
      const end = line.geometry.attributes.instanceEnd;
      return { term, pair, distance, a: [start.getX(0), start.getY(0), start.getZ(0)], b: [end.getX(0), end.getY(0), end.getZ(0)],
        label: line.label.element.style.visibility === 'hidden' ? null : line.label.element.textContent };
    });
  }
}
