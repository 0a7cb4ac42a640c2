/** A panel with nothing to edit in this project (no path, no camera), saying so in its own place. */
export function EmptyPanel({ className, label, text }: { className: string; label: string; text: string }) {
  return <section className={`panel ${className}`} aria-label={label}><p className="muted hint panel-hint">{text}</p></section>;
}
