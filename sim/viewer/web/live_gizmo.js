// Dragging a Cartesian target (a live 3-vector parameter in metres) with a translation gizmo: while
// dragged the target follows the pointer and is sent (at most 20 times a second, and once more when let
// go); otherwise the gizmo sits at the target's value.
import * as THREE from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';

const SEND_INTERVAL_MS = 50;

export class TargetGizmo {
  constructor(view, send) {
    this.send = send;
    this.proxy = new THREE.Object3D();
    view.scene.add(this.proxy);
    this.controls = new TransformControls(view.camera, view.canvas);
    this.controls.setSize(0.8);
    this.controls.attach(this.proxy);
    view.scene.add(this.controls.getHelper());
    this.selected = null;  // {object, parameter}
    this.dragging = false;
    this.lastSent = 0;
    this.holdUntil = 0;
    this.sent = 0;
    this.controls.addEventListener('dragging-changed', (e) => {
      view.controls.enabled = !e.value;
      this.dragging = e.value;
      if (e.value) {
        this.pressedAt = this.proxy.position.clone();
        return;
      }
      // A click on the gizmo that moved nothing sends nothing.
      if (!this.proxy.position.equals(this.pressedAt)) {
        this.sendNow();
        this.holdUntil = performance.now() + 600;  // the states on their way still hold the older target
      }
    });
    this.controls.addEventListener('objectChange', () => {
      if (performance.now() - this.lastSent >= SEND_INTERVAL_MS) this.sendNow();
    });
    this.controls.getHelper().visible = false;
  }

  select(target, value) {
    this.selected = target;
    this.controls.getHelper().visible = Boolean(target);
    this.controls.enabled = Boolean(target);
    if (target && value) this.place(value);
  }

  // The target's value as the session knows it (not while the user drags it).
  place(value) {
    if (this.dragging || performance.now() < this.holdUntil || !value || !value.every(Number.isFinite)) return;
    this.proxy.position.set(value[0], value[1], value[2]);
  }

  sendNow() {
    if (!this.selected) return;
    this.lastSent = performance.now();
    const { x, y, z } = this.proxy.position;
    this.sent += 1;
    this.send({ type: 'set', object: this.selected.object, parameter: this.selected.parameter, value: [x, y, z] });
  }
}
