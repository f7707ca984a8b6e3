// With a fixed canvas size (`size=`), nothing may overlap the canvas: the notices keep to the room
// above it and the frame-time readout to the room below. This measures that room, in CSS pixels,
// into --above-picture and --below-picture on the stage whenever the stage, the canvas or the
// scroll position changes; the style sheet sizes the overlays from them.

export function bindStageClearance(stage: HTMLElement, viewport: HTMLElement, canvas: HTMLCanvasElement): void {
  const measure = () => {
    const room = stage.getBoundingClientRect();
    const picture = canvas.getBoundingClientRect();
    stage.style.setProperty('--above-picture', `${Math.max(0, picture.top - room.top)}px`);
    stage.style.setProperty('--below-picture', `${Math.max(0, room.bottom - picture.bottom)}px`);
  };
  const observer = new ResizeObserver(measure);
  observer.observe(stage);
  observer.observe(canvas);
  viewport.addEventListener('scroll', measure, { passive: true });
  measure();
}
