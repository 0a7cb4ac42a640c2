import './app.css';
import { mountEditor } from '../ui/mountEditor';

void mountEditor(document.getElementById('root')!);
