// @ts-check
// The hover read-out next to the cursor: a small label that follows the pointer over a chart
// (or sits beside the keyboard's marker) and says what the read-out line under the chart says,
// flipped to the cursor's other side near the chart's right or bottom edge so it stays inside.

/**
 * @param {HTMLCanvasElement} canvas
 * @param {HTMLElement} box  the chart's positioned box (the label goes in it)
 * @returns {{ say: (text: string) => void, hide: () => void }}
 */
export function attachReadoutTip(canvas, box) {
  const tip = document.createElement('div');
  tip.className = 'readout-tip';
  tip.id = `${canvas.id}-tip`;
  tip.setAttribute('aria-hidden', 'true'); // the line under the chart is the announced one
  tip.hidden = true;
  box.append(tip);
  /** The pointer in CSS px relative to the box, while it is over the canvas. */
  /** @type {[number, number] | null} */
  let at = null;
  const place = (/** @type {number} */ x, /** @type {number} */ y) => {
    const gap = 14;
    const w = tip.offsetWidth;
    const h = tip.offsetHeight;
    const right = x + gap + w > box.clientWidth;
    const below = y + gap + h > box.clientHeight;
    tip.style.left = `${Math.max(0, right ? x - gap - w : x + gap)}px`;
    tip.style.top = `${Math.max(0, below ? y - gap - h : y + gap)}px`;
  };
  canvas.addEventListener('mousemove', (/** @type {MouseEvent} */ event) => {
    const r = box.getBoundingClientRect();
    at = [event.clientX - r.left, event.clientY - r.top];
  });
  canvas.addEventListener('mouseleave', () => { at = null; });
  return {
    say(text) {
      tip.textContent = text;
      tip.hidden = false;
      if (at) place(at[0], at[1]);
      else {
        // From the keyboard: beside the marker of the point read out.
        const m = /** @type {HTMLElement | null} */ (box.querySelector('.readout-marker:not([hidden])'));
        if (m) place(parseFloat(m.style.left) || 0, parseFloat(m.style.top) || 0);
        else tip.hidden = true;
      }
    },
    hide() { tip.hidden = true; },
  };
}
