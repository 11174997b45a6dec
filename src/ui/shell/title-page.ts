/**
 * The title page's only script: the language switch, the document title that follows it, and the
 * service worker that keeps the lesson for offline use.
 */
import { registerServiceWorker } from './offline';
import { mountPreferences } from './shell';
import { getLanguage, onPreferencesChange } from './preferences';

mountPreferences();
registerServiceWorker();
const titles = {
  pt: 'Rotações e quatérnios — uma aula interativa',
  en: 'Rotations and quaternions — an interactive lesson',
};
const apply = () => (document.title = titles[getLanguage()]);
apply();
onPreferencesChange(apply);
