import { Component, type ReactNode } from 'react';

interface Props {
  children: ReactNode;
  /** Changes whenever the project changes: a new project gets a new try. */
  resetKey: unknown;
  onUndo: () => void;
  onSample: () => void;
}

/**
 * If drawing the panels fails, the project is not lost: the top bar stays, and this says
 * what happened with a way out (undo the change that broke it, or open the sample).
 */
export class PanelBoundary extends Component<Props, { error: Error | null; key: unknown }> {
  override state = { error: null as Error | null, key: this.props.resetKey };

  static getDerivedStateFromError(error: Error) {
    return { error };
  }

  static getDerivedStateFromProps(props: Props, state: { error: Error | null; key: unknown }) {
    return props.resetKey !== state.key ? { error: null, key: props.resetKey } : null;
  }

  override render() {
    if (!this.state.error) return this.props.children;
    return (
      <div className="panel-failure" role="alert">
        <h2>The editor could not draw this project</h2>
        <p>{this.state.error.message}</p>
        <p>Your project is still here and still saved. Undo the last change, or open the sample to keep working.</p>
        <button type="button" onClick={this.props.onUndo}>Undo last change</button>{' '}
        <button type="button" onClick={this.props.onSample}>Open the sample</button>
      </div>
    );
  }
}
