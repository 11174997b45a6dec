/** The title page's only script: the language switch, and the document title that follows it. */
import { mountPreferences } from './shell';
import { getLanguage, onPreferencesChange } from './preferences';

mountPreferences();
const titles = {
  pt: 'Rotações e quatérnios — uma aula interativa',
  en: 'Rotations and quaternions — an interactive lesson',
};
const apply = () => (document.title = titles[getLanguage()]);
apply();
onPreferencesChange(apply);
