/** A string in both of the site's languages: the one shape every translated text has. */
export interface Bilingual {
  readonly pt: string;
  readonly en: string;
}
